// floor_tool on bags, end to end (catkin build only: rosbag): a simulated drive written both as a bag (floor_sim bag)
// and as files (floor_sim drive) gives the same calibration, the same classified frame and, cell for cell, the same
// fused map; 32FC1 images and organized clouds read as the files they were made from; every error names the topic
// or the frame, with its exit code.
#include "floor_features/common/types.h"
#include "floor_features/io/frame_files.h"

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_msgs/TFMessage.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
namespace fs = std::filesystem;

const std::string kTool = FLOOR_TOOL_PATH;
const std::string kSim = FLOOR_SIM_PATH;
const std::string kScene = FLOOR_FEATURES_SOURCE_DIR "/src/sim/scenes/drives/stairs_down_approach.yaml";
constexpr int kFrames = 49;  // 4.8 s at 10 Hz, both ends included
// floor_tool's exit codes (README, Files): an input it cannot use (classify, fuse), a wrong command line (calibrate:
// any input error). Error paths expect the exact code: a crash or a sanitizer's abort is none of them.
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

struct ToolRun
{
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string readText(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int shell(const std::string& command)
{
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The class ids of a map_server map's PNG.
std::vector<std::uint8_t> mapIds(const fs::path& yaml, int& width, int& height)
{
  fs::path png = yaml;
  png.replace_extension(".png");
  int channels = 0;
  std::vector<std::uint8_t> ids;
  std::string error;
  EXPECT_TRUE(readPng8(png.string(), width, height, channels, ids, &error)) << error;
  return ids;
}

/// The YAML's lines but `image:` and `colour_image:` (which name the PNGs beside it).
std::string mapYamlWithoutImage(const fs::path& yaml)
{
  std::stringstream in(readText(yaml));
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("image:", 0) != 0 && line.rfind("colour_image:", 0) != 0)
      out += line + "\n";
  return out;
}

/// A calibration JSON without its stamp (when it was made).
std::string withoutStamp(const std::string& json)
{
  std::stringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"stamp_s\"") == std::string::npos)
      out += line + "\n";
  return out;
}

/// The "cells" object of classify's JSON summary.
std::string cellsOf(const std::string& json)
{
  const std::size_t at = json.find("\"cells\"");
  return at == std::string::npos ? std::string() : json.substr(at, json.find('}', at) - at);
}

/// Cells that differ between two maps of the same size; `known` the cells either knows.
int differingCells(const fs::path& a, const fs::path& b, int& known)
{
  int wa = 0, ha = 0, wb = 0, hb = 0;
  const std::vector<std::uint8_t> ia = mapIds(a, wa, ha), ib = mapIds(b, wb, hb);
  EXPECT_EQ(wa, wb);
  EXPECT_EQ(ha, hb);
  if (ia.size() != ib.size() || ia.empty())
    return -1;
  int differ = 0;
  known = 0;
  for (std::size_t i = 0; i < ia.size(); ++i)
  {
    differ += ia[i] != ib[i] ? 1 : 0;
    known += (ia[i] != 0 || ib[i] != 0) ? 1 : 0;
  }
  return differ;
}

/// One drive, written once for every test: DIR/SEQUENCE.csv + PNGs (floor_sim drive) and DIR/drive.bag
/// (floor_sim bag), both at 10 Hz; and DIR/mixed.bag, made from its frames here.
class FloorToolBagTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    dir_ = fs::temp_directory_path() / ("floor_tool_bag_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string log = (dir_ / "sim.log").string();
    ASSERT_EQ(shell(kSim + " drive " + kScene + " --out " + dir_.string() + " --rate 10 --no-truth > " + log + " 2>&1"),
              0)
        << readText(log);
    ASSERT_EQ(shell(kSim + " bag " + kScene + " --out " + bag() + " --rate 10 --start-time 1000 >> " + log + " 2>&1"),
              0)
        << readText(log);
    const std::string text = readText(dir_ / "intrinsics.txt");
    intrinsics_ = text.substr(0, text.find_first_of("\r\n"));
    // A still scene: no /tf.
    ASSERT_EQ(shell(kSim + " bag " + FLOOR_FEATURES_SOURCE_DIR + "/src/sim/scenes/fig55_four_objects.yaml --out " +
                    stillBag() + " --seconds 0.1 --start-time 1000 >> " + log + " 2>&1"),
              0)
        << readText(log);
    writeMixedBag();
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string bag() { return (dir_ / "drive.bag").string(); }
  static std::string mixedBag() { return (dir_ / "mixed.bag").string(); }
  static std::string stillBag() { return (dir_ / "still.bag").string(); }
  static std::string frameFile(int i)
  {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%04d_depth.png", i);
    return (dir_ / name).string();
  }
  static std::string calibration() { return (dir_ / "calibration.json").string(); }

  /// mixed.bag: the drive's first 5 frames as 32FC1 on /cam/depth/image_rect_raw (+ /cam/depth/camera_info), as
  /// 16UC1 on /cam2/depth/image_raw (+ camera_info), as an organized cloud on /cam/points; an rgb8 image on
  /// /color/image_raw (+ camera_info), a 16UC1 image without camera_info on /lonely/image_raw, and /tf odom ->
  /// base_footprint at frames 2 and 4 only.
  static void writeMixedBag()
  {
    rosbag::Bag in(bag(), rosbag::bagmode::Read);
    rosbag::Bag out(mixedBag(), rosbag::bagmode::Write);
    rosbag::View view(in);
    int image_index = -1;
    sensor_msgs::CameraInfo::ConstPtr info;
    for (const rosbag::MessageInstance& m : view)
    {
      if (m.getTopic() == "/camera/depth/camera_info")
      {
        info = m.instantiate<sensor_msgs::CameraInfo>();
        continue;
      }
      if (m.getTopic() == "/tf")
      {
        const tf2_msgs::TFMessage::ConstPtr tf = m.instantiate<tf2_msgs::TFMessage>();
        const double t_s = tf->transforms[0].header.stamp.toSec() - 1000.0;
        if ((t_s > 0.15 && t_s < 0.25) || (t_s > 0.35 && t_s < 0.45))  // frames 2 and 4: frame 3 interpolated
          out.write("/tf", m.getTime(), *tf);
        continue;
      }
      if (m.getTopic() != "/camera/depth/image_raw" || ++image_index >= 5)
        continue;
      const sensor_msgs::Image::ConstPtr image = m.instantiate<sensor_msgs::Image>();
      ASSERT_TRUE(image && info);
      sensor_msgs::CameraInfo frame_info = *info;
      frame_info.header.stamp = image->header.stamp;
      // 32FC1 in metres, each value as the classifier's 16UC1 reader computes it from millimetres.
      sensor_msgs::Image metres = *image;
      metres.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
      metres.step = image->width * 4u;
      metres.data.resize(static_cast<std::size_t>(metres.step) * image->height);
      OrganizedCloud cloud;
      cloud.width = static_cast<int>(image->width);
      cloud.height = static_cast<int>(image->height);
      for (std::size_t p = 0; p < static_cast<std::size_t>(image->width) * image->height; ++p)
      {
        std::uint16_t mm;
        std::memcpy(&mm, image->data.data() + 2 * p, 2);
        const float m_value = mm == 0 ? std::nanf("") : static_cast<float>(mm) * 0.001f;
        std::memcpy(metres.data.data() + 4 * p, &m_value, 4);
      }
      DepthImageView depth;
      depth.data = image->data.data();
      depth.width = cloud.width;
      depth.height = cloud.height;
      depth.step_bytes = image->step;
      CameraIntrinsics k;
      k.fx = info->K[0];
      k.fy = info->K[4];
      k.cx = info->K[2];
      k.cy = info->K[5];
      k.width = cloud.width;
      k.height = cloud.height;
      depthToCloud(depth, k, cloud);
      sensor_msgs::PointCloud2 points;
      points.header = image->header;
      points.width = image->width;
      points.height = image->height;
      for (int axis = 0; axis < 3; ++axis)
      {
        sensor_msgs::PointField field;
        field.name = std::string(1, "xyz"[axis]);
        field.offset = static_cast<std::uint32_t>(4 * axis);
        field.datatype = sensor_msgs::PointField::FLOAT32;
        field.count = 1;
        points.fields.push_back(field);
      }
      points.point_step = 12;
      points.row_step = 12 * points.width;
      points.data.resize(static_cast<std::size_t>(points.row_step) * points.height);
      std::memcpy(points.data.data(), cloud.points.data(), points.data.size());
      sensor_msgs::Image colour = *image;
      colour.encoding = sensor_msgs::image_encodings::RGB8;
      colour.step = image->width * 3u;
      colour.data.assign(static_cast<std::size_t>(colour.step) * image->height, 128);
      out.write("/cam/depth/image_rect_raw", m.getTime(), metres);
      out.write("/cam/depth/camera_info", m.getTime(), frame_info);
      out.write("/cam2/depth/image_raw", m.getTime(), *image);
      out.write("/cam2/depth/camera_info", m.getTime(), frame_info);
      out.write("/cam/points", m.getTime(), points);
      out.write("/color/image_raw", m.getTime(), colour);
      out.write("/color/camera_info", m.getTime(), frame_info);
      out.write("/lonely/image_raw", m.getTime(), *image);
      if (image_index == 3)
      {
        std::string error;
        ASSERT_TRUE(writePcdCloud((dir_ / "frame_0003_cloud.pcd").string(), cloud, &error)) << error;
      }
    }
    out.close();
  }

  /// Runs `floor_tool ARGS`, stdout and stderr captured.
  ToolRun run(const std::string& args) const
  {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    ToolRun result;
    result.exit_code = shell(kTool + " " + args + " > " + out.string() + " 2> " + err.string());
    result.out = readText(out);
    result.err = readText(err);
    return result;
  }

  static fs::path dir_;
  static std::string intrinsics_;
};

fs::path FloorToolBagTest::dir_;
std::string FloorToolBagTest::intrinsics_;

TEST_F(FloorToolBagTest, CalibrateOnABagEqualsCalibrateOnTheSameFramesAsFiles)
{
  const ToolRun from_bag = run("calibrate " + bag() + " --frame 3 --frames 4 --json " + (dir_ / "bag.json").string());
  ASSERT_EQ(from_bag.exit_code, 0) << from_bag.err;
  const ToolRun from_files =
      run("calibrate " + frameFile(3) + " " + frameFile(4) + " " + frameFile(5) + " " + frameFile(6) +
          " --intrinsics " + intrinsics_ + " --json " + (dir_ / "files.json").string());
  ASSERT_EQ(from_files.exit_code, 0) << from_files.err;
  const std::string json = withoutStamp(readText(dir_ / "bag.json"));
  EXPECT_NE(json.find("\"frames\": 4"), std::string::npos) << json;
  EXPECT_EQ(json, withoutStamp(readText(dir_ / "files.json")));
  // The default: frames 0..9, the default depth topic.
  const ToolRun ten = run("calibrate " + bag() + " --json " + (dir_ / "ten.json").string());
  ASSERT_EQ(ten.exit_code, 0) << ten.err;
  EXPECT_NE(readText(dir_ / "ten.json").find("\"frames\": 10"), std::string::npos);
  // Past the end: the frames there are, said so (the still scene's bag has 3).
  const ToolRun tail = run("calibrate " + stillBag() + " --json " + (dir_ / "tail.json").string());
  ASSERT_EQ(tail.exit_code, 0) << tail.err;
  EXPECT_NE(tail.err.find("3 frames of '/camera/depth/image_raw' from frame 0 (the topic ends there)"),
            std::string::npos)
      << tail.err;
  EXPECT_NE(readText(dir_ / "tail.json").find("\"frames\": 3"), std::string::npos);
}

TEST_F(FloorToolBagTest, ClassifyABagFrameEqualsClassifyOfItsFile)
{
  for (const int frame : { 0, 20, 48 })
  {
    const fs::path bag_map = dir_ / ("bag_" + std::to_string(frame) + ".yaml");
    const fs::path file_map = dir_ / ("file_" + std::to_string(frame) + ".yaml");
    const ToolRun a = run("classify " + bag() + " --frame " + std::to_string(frame) + " --calibration " +
                          calibration() + " --map " + bag_map.string());
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const ToolRun b = run("classify " + frameFile(frame) + " --intrinsics " + intrinsics_ + " --calibration " +
                          calibration() + " --map " + file_map.string());
    ASSERT_EQ(b.exit_code, 0) << b.err;
    int known = 0;
    EXPECT_EQ(differingCells(bag_map, file_map, known), 0) << "frame " << frame;
    EXPECT_GT(known, 5000) << "frame " << frame;
    EXPECT_EQ(mapYamlWithoutImage(bag_map), mapYamlWithoutImage(file_map));
    EXPECT_EQ(cellsOf(a.out), cellsOf(b.out));
  }
}

TEST_F(FloorToolBagTest, BenchmarkRunsOnABagFrame)
{
  const ToolRun r = run("benchmark " + bag() + " --frame 10 --repeat 2 --calibration " + calibration());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(bag() + ":/camera/depth/image_raw#10: depth image"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frame"), std::string::npos);
}

TEST_F(FloorToolBagTest, Float32ImagesAndOrganizedCloudsReadAsTheirFiles)
{
  const fs::path metres = dir_ / "metres.yaml", png = dir_ / "png.yaml", points = dir_ / "points.yaml",
                 pcd = dir_ / "pcd.yaml";
  const ToolRun a = run("classify " + mixedBag() + " --topic /cam/depth/image_rect_raw --frame 3 --calibration " +
                        calibration() + " --map " + metres.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const ToolRun b = run("classify " + frameFile(3) + " --intrinsics " + intrinsics_ + " --calibration " +
                        calibration() + " --map " + png.string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  int known = 0;
  EXPECT_EQ(differingCells(metres, png, known), 0);
  EXPECT_GT(known, 5000);
  // A topic name without the leading slash is the bag's topic too.
  const ToolRun c = run("classify " + mixedBag() + " --topic cam/points --frame 3 --calibration " + calibration() +
                        " --map " + points.string());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const ToolRun d = run("classify " + (dir_ / "frame_0003_cloud.pcd").string() + " --calibration " + calibration() +
                        " --map " + pcd.string());
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(differingCells(points, pcd, known), 0);
  EXPECT_GT(known, 5000);
  // The calibration takes the cloud topic too.
  const ToolRun e = run("calibrate " + mixedBag() + " --topic /cam/points --frames 5");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("\"frames\": 5"), std::string::npos) << e.out;
}

TEST_F(FloorToolBagTest, FuseOfABagEqualsFuseOfTheSequenceCellForCell)
{
  const fs::path bag_map = dir_ / "fused_bag.yaml", csv_map = dir_ / "fused_csv.yaml";
  const ToolRun a = run("fuse " + bag() + " --calibration " + calibration() + " --map " + bag_map.string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const ToolRun b = run("fuse " + (dir_ / "SEQUENCE.csv").string() + " --intrinsics " + intrinsics_ +
                        " --calibration " + calibration() + " --map " + csv_map.string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.out.find("\"frames\": " + std::to_string(kFrames)), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("\"skipped_no_pose\": 0"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("\"topic\": \"/camera/depth/image_raw\""), std::string::npos) << a.out;
  int known = 0;
  const int differ = differingCells(bag_map, csv_map, known);
  std::printf("fuse: bag vs SEQUENCE.csv: %d cells differ of %d known\n", differ, known);
  EXPECT_EQ(differ, 0) << "of " << known << " known";
  EXPECT_GT(known, 20000);
  EXPECT_EQ(mapYamlWithoutImage(bag_map), mapYamlWithoutImage(csv_map));
}

TEST_F(FloorToolBagTest, FuseSkipsAndCountsFramesWithoutAPose)
{
  const ToolRun r = run("fuse " + mixedBag() + " --topic /cam2/depth/image_raw --calibration " + calibration() +
                        " --map " + (dir_ / "partial.yaml").string() + " --snapshots " + (dir_ / "snaps").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"frames\": 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"skipped_no_pose\": 2"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("2 frames of '/cam2/depth/image_raw' skipped: no odom -> base_footprint in /tf at their stamps"),
            std::string::npos)
      << r.err;
  // Frame 3, between two poses, is interpolated. Snapshots are numbered by the frame of the topic: the skipped frames
  // have none.
  EXPECT_FALSE(fs::exists(dir_ / "snaps" / "frame_0001.yaml"));
  EXPECT_TRUE(fs::exists(dir_ / "snaps" / "frame_0002.yaml"));
  EXPECT_TRUE(fs::exists(dir_ / "snaps" / "frame_0003.yaml"));
  EXPECT_TRUE(fs::exists(dir_ / "snaps" / "frame_0004.yaml"));
  // A frame the bag's tf does not name at all: every frame skipped, an error.
  const ToolRun none =
      run("fuse " + mixedBag() + " --topic /cam2/depth/image_raw --base-frame base_link --calibration " +
          calibration() + " --map " + (dir_ / "none.yaml").string());
  EXPECT_EQ(none.exit_code, kExitFailed) << none.err;
  EXPECT_NE(none.err.find(": no frame of '/cam2/depth/image_raw' has a pose (odom -> base_link in /tf)"),
            std::string::npos)
      << none.err;
}

TEST_F(FloorToolBagTest, ErrorsNameTheTopicOrTheFrame)
{
  const std::string classify_tail = " --calibration " + calibration() + " --map " + (dir_ / "e.yaml").string();
  struct Case
  {
    std::string args;
    int exit_code;
    std::string message;
  };
  const std::vector<Case> cases = {
    { "classify " + bag() + " --topic /camera/depth/nope" + classify_tail, kExitFailed,
      "floor_tool classify: " + bag() +
          " has no topic '/camera/depth/nope' (its topics: /camera/depth/camera_info (sensor_msgs/CameraInfo), "
          "/camera/depth/image_raw (sensor_msgs/Image), /tf (tf2_msgs/TFMessage))\n" },
    { "classify " + bag() + " --frame 49" + classify_tail, kExitFailed,
      "floor_tool classify: frame 49 is out of range: '/camera/depth/image_raw' in " + bag() +
          " has 49 frames (0..48)\n" },
    { "classify " + bag() + " --frame -1" + classify_tail, kExitFailed,
      "floor_tool classify: --frame -1: frames are counted from 0\n" },
    { "classify " + bag() + " --topic /tf" + classify_tail, kExitFailed,
      "floor_tool classify: '/tf' in " + bag() +
          " is a tf2_msgs/TFMessage, not a sensor_msgs/Image depth image or a sensor_msgs/PointCloud2\n" },
    { "classify " + mixedBag() + " --topic /lonely/image_raw" + classify_tail, kExitFailed,
      "floor_tool classify: no camera_info for '/lonely/image_raw': " + mixedBag() +
          " has no sensor_msgs/CameraInfo topic '/lonely/camera_info' beside it\n" },
    { "classify " + mixedBag() + " --topic /color/image_raw --frame 2" + classify_tail, kExitFailed,
      "floor_tool classify: '/color/image_raw' frame 2 in " + mixedBag() +
          ": depth encoding 'rgb8' is not 16UC1 (mm) or 32FC1 (m)\n" },
    { "classify " + mixedBag() + classify_tail, kExitFailed,
      "floor_tool classify: " + mixedBag() +
          " has 3 depth image topics (/cam/depth/image_rect_raw, /cam2/depth/image_raw, /lonely/image_raw): pick "
          "one with --topic\n" },
    { "classify " + bag() + " --intrinsics " + intrinsics_ + classify_tail, kExitFailed,
      "floor_tool classify: --intrinsics/--depth-scale are for depth-image files: a bag's camera_info gives the "
      "intrinsics, and REP 118 the depth unit\n" },
    { "calibrate " + bag() + " --topic /nope", kExitUsage,
      "floor_tool calibrate: " + bag() +
          " has no topic '/nope' (its topics: /camera/depth/camera_info (sensor_msgs/CameraInfo), "
          "/camera/depth/image_raw (sensor_msgs/Image), /tf (tf2_msgs/TFMessage))\n" },
    { "calibrate " + frameFile(0) + " --intrinsics " + intrinsics_ + " --frames 3", kExitUsage,
      "floor_tool calibrate: --frames is for .bag inputs, not '" + frameFile(0) + "'\n" },
    { "classify " + frameFile(0) + " --intrinsics " + intrinsics_ + " --frame 3" + classify_tail, kExitFailed,
      "floor_tool classify: --topic/--frame are for .bag inputs, not '" + frameFile(0) + "'\n" },
    { "fuse " + bag() + " --frame 3" + classify_tail, kExitUsage,
      "floor_tool fuse: --frame is for calibrate, classify and benchmark: fuse takes every frame\n" },
    { "fuse " + stillBag() + classify_tail, kExitFailed,
      "floor_tool fuse: " + stillBag() + " has no /tf: fuse needs odom -> base_footprint at each frame's stamp\n" },
    { "fuse " + (dir_ / "nothing.bag").string() + classify_tail, kExitFailed,
      "floor_tool fuse: cannot read bag '" + (dir_ / "nothing.bag").string() },
  };
  for (const Case& c : cases)
  {
    const ToolRun r = run(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    if (c.message.back() == '\n')
      EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nwanted: " << c.message << "got: " << r.err;
    else
      EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << c.args << "\nwanted: " << c.message << "\ngot: " << r.err;
  }
}

}  // namespace
}  // namespace floor_features
