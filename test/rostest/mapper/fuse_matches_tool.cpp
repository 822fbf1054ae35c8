// The floor mapper on a drive against floor_tool fuse on the same drive: cell for cell the same map.
#include "floor_features/GridMap.h"
#include "floor_features/io/class_map.h"
#include "floor_features/io/frame_files.h"

#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
using floor_features::test::waitFor;

constexpr int kFrames = 49;  // stairs_down_approach, 4.8 s at 10 Hz

std::string readText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class FuseMatchesToolTest : public testing::Test
{
protected:
  void SetUp() override
  {
    depth_sub_ = nh_.subscribe<sensor_msgs::Image>("/camera/depth/image_raw", 100,
                                                   [this](const sensor_msgs::Image::ConstPtr& m)
                                                   {
                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                     stamps_.push_back(m->header.stamp);
                                                   });
    map_sub_ = nh_.subscribe<GridMap>("/camera/floor_mapper/grid_map", 100,
                                      [this](const GridMap::ConstPtr& m)
                                      {
                                        std::lock_guard<std::mutex> lock(mutex_);
                                        maps_[m->info.header.stamp] = m;
                                        // Keep memory bounded: only the maps of frames not yet matched.
                                        while (maps_.size() > 80)
                                          maps_.erase(maps_.begin());
                                      });
    diagnostics_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 50,
        [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
        {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const diagnostic_msgs::DiagnosticStatus& status : m->status)
            for (const diagnostic_msgs::KeyValue& kv : status.values)
              values_[status.name + "/" + kv.key] = kv.value;
        });
  }

  /// The mapper's map made from the last frame of the drive, once both have come.
  GridMap::ConstPtr lastFrameMap()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (static_cast<int>(stamps_.size()) < kFrames)
      return nullptr;
    const auto it = maps_.find(stamps_[kFrames - 1]);
    return it == maps_.end() ? nullptr : it->second;
  }
  std::string value(const std::string& node, const std::string& key)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& entry : values_)
      if (entry.first.find(node) != std::string::npos && entry.first.size() > key.size() &&
          entry.first.compare(entry.first.size() - key.size(), key.size(), key) == 0)
        return entry.second;
    return std::string();
  }

  ros::NodeHandle nh_;
  std::mutex mutex_;
  std::vector<ros::Time> stamps_;
  std::map<ros::Time, GridMap::ConstPtr> maps_;
  std::map<std::string, std::string> values_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber depth_sub_, map_sub_, diagnostics_sub_;
};

TEST_F(FuseMatchesToolTest, MapperAndToolMakeTheSameMapOfADrive)
{
  // The same drive on files, written meanwhile at the lowest priority (the nodelets' drive must drop no frame).
  const std::string dir = "/tmp/fuse_matches_tool_" + std::to_string(::getpid());
  const std::string sim = "nice -n 19 " + std::string(FLOOR_SIM_PATH) + " drive " + FLOOR_FEATURES_SOURCE_DIR +
                          "/src/sim/scenes/drives/stairs_down_approach.yaml --out " + dir + " --rate 10 --no-truth > " +
                          dir + ".sim.log 2>&1";
  std::future<int> sim_status = std::async(std::launch::async, [&sim] { return std::system(sim.c_str()); });

  ASSERT_TRUE(waitFor([&] { return lastFrameMap() != nullptr; }, 180.0))
      << "no map for the drive's last frame (frames seen: " << stamps_.size() << ")";
  const GridMap::ConstPtr nodelet_map = lastFrameMap();
  // None dropped: every frame was classified (no refusal, no sequence gap) and every grid fused.
  ASSERT_TRUE(waitFor([&] { return !value("floor_classifier", "/frames refused").empty(); }, 10.0));
  EXPECT_EQ(value("floor_classifier", "/frames refused"), "0");
  EXPECT_EQ(value("floor_classifier", "/frames dropped (sequence gaps)"), "0");
  EXPECT_EQ(value("floor_mapper", "/grids refused"), "0");

  ASSERT_EQ(sim_status.get(), 0) << readText(dir + ".sim.log");
  const std::string intrinsics = readText(dir + "/intrinsics.txt");
  const std::string fuse = std::string(FLOOR_TOOL_PATH) + " fuse " + dir + "/SEQUENCE.csv --calibration " +
                           FLOOR_FEATURES_SOURCE_DIR + "/test/rostest/data/drive_calibration.json --intrinsics " +
                           intrinsics.substr(0, intrinsics.find_first_of("\r\n")) + " --map " + dir + "/fused.yaml > " +
                           dir + ".fuse.log 2>&1";
  ASSERT_EQ(std::system(fuse.c_str()), 0) << readText(dir + ".fuse.log");
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> tool_ids;
  std::string error;
  ASSERT_TRUE(readPng8(dir + "/fused.png", width, height, channels, tool_ids, &error)) << error;

  // The nodelet's class layer as the same map_server image.
  const auto it = std::find(nodelet_map->layers.begin(), nodelet_map->layers.end(), "class");
  ASSERT_NE(it, nodelet_map->layers.end());
  const std::vector<float>& data = nodelet_map->data[static_cast<std::size_t>(it - nodelet_map->layers.begin())].data;
  const int rows = static_cast<int>(std::lround(nodelet_map->info.length_x / nodelet_map->info.resolution));
  const int cols = static_cast<int>(std::lround(nodelet_map->info.length_y / nodelet_map->info.resolution));
  ASSERT_EQ(data.size(), static_cast<std::size_t>(rows * cols));
  ClassMatrix classes(rows, cols);
  for (int i = 0; i < rows * cols; ++i)
    classes(i) = static_cast<std::uint8_t>(data[static_cast<std::size_t>(i)]);
  int nodelet_width = 0, nodelet_height = 0;
  std::vector<std::uint8_t> nodelet_ids;
  classMapImage(classes, false, nodelet_width, nodelet_height, nodelet_ids);
  ASSERT_EQ(nodelet_width, width);
  ASSERT_EQ(nodelet_height, height);
  int differ = 0, known = 0;
  for (std::size_t i = 0; i < tool_ids.size(); ++i)
  {
    differ += tool_ids[i] != nodelet_ids[i] ? 1 : 0;
    known += tool_ids[i] != 0 ? 1 : 0;
  }
  EXPECT_EQ(differ, 0) << "cells that differ, of " << known << " known";
  EXPECT_GT(known, 20000) << "the drive's map is nearly empty";
  // The same place in odom: the YAML's origin is the nodelet map's (min x, min y) corner.
  const std::string yaml = readText(dir + "/fused.yaml");
  double ox = 0.0, oy = 0.0;
  ASSERT_EQ(std::sscanf(yaml.c_str() + yaml.find("origin:"), "origin: [%lf, %lf", &ox, &oy), 2) << yaml;
  EXPECT_NEAR(ox, nodelet_map->info.pose.position.x - 0.5 * nodelet_map->info.length_x, 1e-6);
  EXPECT_NEAR(oy, nodelet_map->info.pose.position.y - 0.5 * nodelet_map->info.length_y, 1e-6);
  std::system(("rm -rf " + dir + " " + dir + ".sim.log " + dir + ".fuse.log").c_str());
}

}  // namespace
}  // namespace floor_features

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "rostest_fuse_matches_tool", 3);
}
