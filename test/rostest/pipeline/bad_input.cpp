// Bad input against the running nodelets. The test node is the camera: it sends a level floor
// (so the oracle "no drivable cell" can fail: good frames give drivable cells) and every kind of bad frame,
// each for a while, then checks, for the frames of that case, that every costmap the classifier published
// has no drivable cell, that the classifier's diagnostics named the reason, and that good frames afterwards
// are classified again. The manager must survive it all (the last test looks).
#include "floor_features/common/plane.h"
#include "floor_features/common/types.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include "support/wait_for.h"

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
namespace enc = sensor_msgs::image_encodings;
constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr double kPitchRad = 40.0 * M_PI / 180.0;
constexpr double kFrameRateHz = 15.0;

using floor_features::test::waitFor;

sensor_msgs::CameraInfo goodInfo()
{
  sensor_msgs::CameraInfo info;
  info.header.frame_id = "camera_depth_optical_frame";
  info.width = kWidth;
  info.height = kHeight;
  const double f = 0.5 * kWidth / std::tan(0.5 * 58.5 * M_PI / 180.0);
  info.K = { f, 0.0, 0.5 * (kWidth - 1), 0.0, f, 0.5 * (kHeight - 1), 0.0, 0.0, 1.0 };
  return info;
}

// A level floor seen from 1 m at 40 deg: depth along each pixel's ray [mm], 0 beyond 6 m.
sensor_msgs::Image goodImage()
{
  const sensor_msgs::CameraInfo info = goodInfo();
  sensor_msgs::Image image;
  image.header.frame_id = "camera_depth_optical_frame";
  image.width = kWidth;
  image.height = kHeight;
  image.encoding = enc::TYPE_16UC1;
  image.step = kWidth * 2;
  image.data.resize(image.step * kHeight);
  const Eigen::Vector3d n(0.0, -std::cos(kPitchRad), -std::sin(kPitchRad));
  for (int row = 0; row < kHeight; ++row)
    for (int col = 0; col < kWidth; ++col)
    {
      const Eigen::Vector3d ray((col - info.K[2]) / info.K[0], (row - info.K[5]) / info.K[4], 1.0);
      const double t = -1.0 / n.dot(ray);  // depth, since ray.z = 1
      const std::uint16_t mm = t > 0.0 && t < 6.0 ? static_cast<std::uint16_t>(std::lround(t * 1000.0)) : 0;
      std::memcpy(&image.data[(row * kWidth + col) * 2], &mm, 2);
    }
  return image;
}

sensor_msgs::Image constantImage32(float metres)
{
  sensor_msgs::Image image = goodImage();
  image.encoding = enc::TYPE_32FC1;
  image.step = kWidth * 4;
  image.data.resize(image.step * kHeight);
  for (int i = 0; i < kWidth * kHeight; ++i)
    std::memcpy(&image.data[4 * i], &metres, 4);
  return image;
}

sensor_msgs::Image constantImage16(std::uint16_t millimetres)
{
  sensor_msgs::Image image = goodImage();
  for (int i = 0; i < kWidth * kHeight; ++i)
    std::memcpy(&image.data[2 * i], &millimetres, 2);
  return image;
}

sensor_msgs::PointCloud2 cloudOf(const sensor_msgs::Image& image, int rows)
{
  DepthImageView view;
  view.data = image.data.data();
  view.width = static_cast<int>(image.width);
  view.height = static_cast<int>(image.height);
  view.step_bytes = image.step;
  const sensor_msgs::CameraInfo info = goodInfo();
  CameraIntrinsics k;
  k.fx = info.K[0];
  k.fy = info.K[4];
  k.cx = info.K[2];
  k.cy = info.K[5];
  k.width = kWidth;
  k.height = kHeight;
  OrganizedCloud cloud;
  depthToCloud(view, k, cloud);
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = "camera_depth_optical_frame";
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(cloud.points.size());
  msg.height = static_cast<std::uint32_t>(rows);
  msg.width = static_cast<std::uint32_t>(cloud.points.size() / static_cast<std::size_t>(rows));
  msg.row_step = msg.width * msg.point_step;
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x");
  for (const Eigen::Vector3f& p : cloud.points)
  {
    x[0] = p.x();
    x[1] = p.y();
    x[2] = p.z();
    ++x;
  }
  return msg;
}

// What the test sees of the nodelets.
class Rig
{
public:
  Rig()
  {
    image_pub_ = nh_.advertise<sensor_msgs::Image>("/camera/depth/image_raw", 2);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("/camera/depth/camera_info", 2);
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("/camera/points", 2);
    costmap_sub_ =
        nh_.subscribe<nav_msgs::OccupancyGrid>("/camera/floor_classifier/costmap", 30,
                                               [this](const nav_msgs::OccupancyGrid::ConstPtr& m) { onMap(m, maps_); });
    cloud_costmap_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>("/camera/floor_classifier_cloud/costmap", 30,
                                                                [this](const nav_msgs::OccupancyGrid::ConstPtr& m)
                                                                { onMap(m, cloud_maps_); });
    diagnostics_sub_ =
        nh_.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50,
                                                        [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
                                                        {
                                                          std::lock_guard<std::mutex> lock(mutex_);
                                                          for (const auto& status : m->status)
                                                            statuses_.push_back(status);
                                                        });
    rosout_sub_ = nh_.subscribe<rosgraph_msgs::Log>(
        "/rosout", 200,
        [this](const rosgraph_msgs::Log::ConstPtr& m)
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (m->level >= rosgraph_msgs::Log::ERROR && m->msg.find("publishing all cells unknown") != std::string::npos)
            ++unknown_errors_logged_;
        });
  }

  struct MapRecord
  {
    int drivable = 0;  // the most of any map with this stamp
    int cells = 0;
    int count = 0;  // maps with this stamp (frames without a stamp all share one)
  };
  using Maps = std::map<ros::Time, MapRecord>;

  // Sends frames at kFrameRateHz until `done` holds for the stamps sent so far (or `timeout_s` passes); `make`
  // fills in each frame (stamp preset to now). Returns the stamps sent.
  using Done = std::function<bool(const std::set<ros::Time>&)>;
  using Make = std::function<void(sensor_msgs::Image&, sensor_msgs::CameraInfo&)>;
  std::set<ros::Time> sendUntil(const Done& done, double timeout_s, const Make& make, bool with_info = true)
  {
    return repeatUntil(done, timeout_s,
                       [&]
                       {
                         sensor_msgs::ImagePtr image(new sensor_msgs::Image(goodImage_));
                         sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo(goodInfo_));
                         image->header.stamp = ros::Time::now();
                         make(*image, *info);
                         info->header.stamp = image->header.stamp;
                         if (with_info)
                           info_pub_.publish(info);
                         image_pub_.publish(image);
                         return image->header.stamp;
                       });
  }
  // The same with point clouds.
  using MakeCloud = std::function<void(sensor_msgs::PointCloud2&)>;
  std::set<ros::Time> sendCloudsUntil(const Done& done, double timeout_s, const MakeCloud& make)
  {
    return repeatUntil(done, timeout_s,
                       [&]
                       {
                         sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2(goodCloud_));
                         cloud->header.stamp = ros::Time::now();
                         make(*cloud);
                         cloud_pub_.publish(cloud);
                         return cloud->header.stamp;
                       });
  }
  // Good frames until one of them is classified with a floor (at most `timeout_s`) and `also` holds: the maps of
  // every frame sent before them are in then (one classifier takes its frames in order).
  std::set<ros::Time> sendGoodUntilClassified(
      double timeout_s = 10.0, const std::function<bool()>& also = [] { return true; })
  {
    return sendUntil(classifiedWithFloor(false, also), timeout_s, [](sensor_msgs::Image&, sensor_msgs::CameraInfo&) {});
  }
  std::set<ros::Time> sendGoodCloudsUntilClassified(
      double timeout_s = 10.0, const std::function<bool()>& also = [] { return true; })
  {
    return sendCloudsUntil(classifiedWithFloor(true, also), timeout_s, [](sensor_msgs::PointCloud2&) {});
  }

  // The costmaps received so far for these input stamps.
  Maps mapsFor(const std::set<ros::Time>& stamps, bool cloud = false)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Maps out;
    for (const auto& entry : cloud ? cloud_maps_ : maps_)
      if (stamps.count(entry.first))
        out.insert(entry);
    return out;
  }
  static int answered(const Maps& maps)
  {
    int count = 0;
    for (const auto& entry : maps)
      count += entry.second.count;
    return count;
  }
  static int maxDrivable(const Maps& maps)
  {
    int most = 0;
    for (const auto& entry : maps)
      most = std::max(most, entry.second.drivable);
    return most;
  }

  // A status of that name (prefix "<node>: ") reported since `since` with at least that level and text.
  bool reported(const std::string& name, int min_level, const std::string& text, std::size_t since)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = since; i < statuses_.size(); ++i)
    {
      const auto& s = statuses_[i];
      if (s.name.find(name + ": ") != std::string::npos && s.level >= min_level &&
          s.message.find(text) != std::string::npos)
        return true;
    }
    return false;
  }
  std::string lastStatus(const std::string& name)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = statuses_.rbegin(); it != statuses_.rend(); ++it)
      if (it->name.find(name + ": ") != std::string::npos)
        return std::to_string(it->level) + " '" + it->message + "'";
    return "none";
  }
  // The message of the latest status of that name ("" before any).
  std::string lastMessage(const std::string& name)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = statuses_.rbegin(); it != statuses_.rend(); ++it)
      if (it->name.find(name + ": ") != std::string::npos)
        return it->message;
    return "";
  }
  // Both classifiers have subscribed to their inputs (they do lazily, once they see the costmap subscriptions)
  // and the diagnostics reach this node.
  bool connected() const
  {
    return image_pub_.getNumSubscribers() > 0 && info_pub_.getNumSubscribers() > 0 &&
           cloud_pub_.getNumSubscribers() > 0 && diagnostics_sub_.getNumPublishers() > 0;
  }
  std::size_t statusCount()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return statuses_.size();
  }
  int unknownErrorsLogged()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return unknown_errors_logged_;
  }
  ros::Time lastMapStamp(bool cloud = false)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const Maps& maps = cloud ? cloud_maps_ : maps_;
    return maps.empty() ? ros::Time() : maps.rbegin()->first;
  }
  Maps allMaps()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return maps_;
  }

  void publishTf()
  {
    Plane floor;
    floor.normal = Eigen::Vector3d(0.0, -std::cos(kPitchRad), -std::sin(kPitchRad));
    floor.d = 1.0;
    geometry_msgs::TransformStamped transform = tf2::eigenToTransform(baseFromCamera(floor));
    transform.header.stamp = ros::Time::now();
    transform.header.frame_id = "base_footprint";
    transform.child_frame_id = "camera_depth_optical_frame";
    broadcaster_.sendTransform(transform);
  }

  // Listening from the start: every transform published during the run is in it.
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_ { tf_buffer_ };

  const sensor_msgs::Image goodImage_ = goodImage();
  const sensor_msgs::CameraInfo goodInfo_ = goodInfo();
  const sensor_msgs::PointCloud2 goodCloud_ = cloudOf(goodImage(), kHeight);

private:
  // Calls `publish_one` (it publishes a frame stamped now and returns the stamp) at kFrameRateHz until `done` holds for
  // the stamps sent so far or `timeout_s` passes. Returns the stamps sent.
  template <typename PublishOne>
  std::set<ros::Time> repeatUntil(const Done& done, double timeout_s, const PublishOne& publish_one)
  {
    std::set<ros::Time> stamps;
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      stamps.insert(publish_one());
      ros::WallDuration(1.0 / kFrameRateHz).sleep();
      if (done(stamps))
        break;
    }
    return stamps;
  }
  // Done when a frame sent (of the depth images, or of the clouds) is classified with a floor and `also` holds.
  Done classifiedWithFloor(bool cloud, const std::function<bool()>& also)
  {
    return [this, cloud, also](const std::set<ros::Time>& sent)
    { return maxDrivable(mapsFor(sent, cloud)) > 500 && also(); };
  }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& map, Maps& maps)
  {
    int drivable = 0;
    for (const std::int8_t cost : map->data)
      drivable += cost >= 0 && cost < 100 ? 1 : 0;
    std::lock_guard<std::mutex> lock(mutex_);
    MapRecord& record = maps[map->header.stamp];
    record.cells = static_cast<int>(map->data.size());
    record.drivable = std::max(record.drivable, drivable);
    ++record.count;
  }

  ros::NodeHandle nh_;
  ros::Publisher image_pub_, info_pub_, cloud_pub_;
  tf2_ros::StaticTransformBroadcaster broadcaster_;
  std::mutex mutex_;
  Maps maps_, cloud_maps_;
  std::vector<diagnostic_msgs::DiagnosticStatus> statuses_;
  int unknown_errors_logged_ = 0;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber costmap_sub_, cloud_costmap_sub_, diagnostics_sub_, rosout_sub_;
};

Rig* rig = nullptr;
const ros::WallTime test_start = ros::WallTime::now();
constexpr int kError = diagnostic_msgs::DiagnosticStatus::ERROR;
constexpr int kWarn = diagnostic_msgs::DiagnosticStatus::WARN;

// How long a case may take to show what it waits for: only a failing case waits that long.
constexpr double kCaseTimeoutS = 10.0;
// Bad frames a case sends at least (the checks need 3 answered).
constexpr int kMinBadAnswers = 5;

// The index from which the diagnostics of `node` can only speak of frames sent from now on. A status comes on
// another connection than the maps, so one the classifier made before it took the last good frames can arrive
// after their maps; where the case before named the same reason, that status would pass for this case's. Then the
// line is the next "classifying": every status after it was made after a good frame, so after the case before.
std::size_t freshStatuses(const std::string& node, const std::string& reason, bool cloud)
{
  static std::map<std::string, std::string> reason_before;
  const bool same = !reason.empty() && reason_before[node] == reason;
  reason_before[node] = reason;
  if (!same)
    return rig->statusCount();
  std::size_t since = rig->statusCount();
  bool seen = false;
  const auto classifying = [&]
  {
    if (rig->lastMessage(node) != "classifying")
      return false;
    since = rig->statusCount();
    seen = true;
    return true;
  };
  if (cloud)
    rig->sendGoodCloudsUntilClassified(kCaseTimeoutS, classifying);
  else
    rig->sendGoodUntilClassified(kCaseTimeoutS, classifying);
  EXPECT_TRUE(seen) << "good frames, yet the diagnostics say " << rig->lastStatus(node);
  return since;
}

// Sends the bad frames until the classifier has answered a few of them and its diagnostics named the reason,
// then good frames until one is classified; checks nothing drivable came of the bad ones (all their maps are in
// once a later frame's is) and that the good frames are classified again.
// `skip_first`: camera_info and image come on separate connections, so the first images of a camera_info
// case can still pair with the previous, good camera_info; those maps are real evidence and not checked.
void expectDepthCaseSafe(const std::string& what,
                         const std::function<void(sensor_msgs::Image&, sensor_msgs::CameraInfo&)>& make,
                         const std::string& reason, int level = kError, int skip_first = 0)
{
  SCOPED_TRACE(what);
  const std::size_t since = freshStatuses("floor_classifier", reason, false);
  const auto checked = [skip_first](std::set<ros::Time> stamps)
  {
    for (int i = 0; i < skip_first && !stamps.empty(); ++i)
      stamps.erase(stamps.begin());
    return stamps;
  };
  const auto diagnosed = [&] { return reason.empty() || rig->reported("floor_classifier", level, reason, since); };
  const std::set<ros::Time> bad =
      checked(rig->sendUntil([&](const std::set<ros::Time>& sent)
                             { return Rig::answered(rig->mapsFor(checked(sent))) >= kMinBadAnswers && diagnosed(); },
                             kCaseTimeoutS, make));
  const std::set<ros::Time> good = rig->sendGoodUntilClassified();
  const Rig::Maps maps = rig->mapsFor(bad);
  EXPECT_GE(Rig::answered(maps), 3) << "the classifier answered too few of " << bad.size() << " bad frames";
  EXPECT_EQ(Rig::maxDrivable(maps), 0) << "drivable cells from bad data";
  EXPECT_TRUE(diagnosed()) << "no diagnostics naming '" << reason << "'; last: " << rig->lastStatus("floor_classifier");
  EXPECT_GT(Rig::maxDrivable(rig->mapsFor(good)), 500) << "good frames after the bad ones are not classified";
}
}  // namespace

TEST(BadInput, NoCameraInfoThenNoTfThenLateTf)
{
  // Before any camera_info and before the calibration's tf: frames come, nothing drivable. Each step's maps are
  // all in once the next step's are.
  const std::size_t since = rig->statusCount();
  const auto answeredAndReported = [&](const std::string& reason)
  {
    return [&, reason](const std::set<ros::Time>& sent)
    {
      return Rig::answered(rig->mapsFor(sent)) >= kMinBadAnswers &&
             rig->reported("floor_classifier", kError, reason, since);
    };
  };
  const std::set<ros::Time> no_info = rig->sendUntil(
      answeredAndReported("no camera_info"), kCaseTimeoutS, [](sensor_msgs::Image&, sensor_msgs::CameraInfo&) {},
      false);
  // camera_info now, but no tf yet
  const std::set<ros::Time> no_tf = rig->sendUntil(answeredAndReported("no transform"), kCaseTimeoutS,
                                                   [](sensor_msgs::Image&, sensor_msgs::CameraInfo&) {});
  Rig::Maps maps = rig->mapsFor(no_info);
  EXPECT_GE(Rig::answered(maps), 3);
  EXPECT_EQ(Rig::maxDrivable(maps), 0);
  EXPECT_TRUE(rig->reported("floor_classifier", kError, "no camera_info", since))
      << rig->lastStatus("floor_classifier");

  // The calibration arrives late: the same frames are now evidence of a floor.
  rig->publishTf();
  const std::set<ros::Time> late_tf = rig->sendGoodUntilClassified(
      kCaseTimeoutS, [&] { return rig->reported("floor_classifier", 0, "classifying", since); });
  maps = rig->mapsFor(no_tf);
  EXPECT_GE(Rig::answered(maps), 3);
  EXPECT_EQ(Rig::maxDrivable(maps), 0);
  EXPECT_TRUE(rig->reported("floor_classifier", kError, "no transform", since)) << rig->lastStatus("floor_classifier");
  EXPECT_GT(Rig::maxDrivable(rig->mapsFor(late_tf)), 500);
  EXPECT_TRUE(rig->reported("floor_classifier", 0, "classifying", since)) << rig->lastStatus("floor_classifier");
}

TEST(BadInput, EncodingsSizesAndTruncation)
{
  expectDepthCaseSafe(
      "rgb8", [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.encoding = enc::RGB8; }, "encoding 'rgb8'");
  expectDepthCaseSafe(
      "64FC1", [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.encoding = enc::TYPE_64FC1; },
      "encoding '64FC1'");
  expectDepthCaseSafe(
      "width", [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.width += 1; }, "row step");
  expectDepthCaseSafe(
      "height", [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.height += 1; }, "need");
  expectDepthCaseSafe(
      "truncated", [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.data.resize(1000); }, "need");
  expectDepthCaseSafe(
      "empty",
      [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&)
      {
        const std_msgs::Header header = i.header;
        i = sensor_msgs::Image();
        i.header = header;
      },
      "encoding ''");
}

TEST(BadInput, CameraInfo)
{
  constexpr int kSkip = 3;  // see expectDepthCaseSafe
  expectDepthCaseSafe(
      "zeros", [](sensor_msgs::Image&, sensor_msgs::CameraInfo& c) { c.K.fill(0.0); }, "focal", kError, kSkip);
  expectDepthCaseSafe(
      "nan", [](sensor_msgs::Image&, sensor_msgs::CameraInfo& c) { c.K[0] = std::nan(""); }, "focal", kError, kSkip);
  expectDepthCaseSafe(
      "off-image centre", [](sensor_msgs::Image&, sensor_msgs::CameraInfo& c) { c.K[2] = -400.0; }, "principal point",
      kError, kSkip);
  expectDepthCaseSafe(
      "size",
      [](sensor_msgs::Image&, sensor_msgs::CameraInfo& c)
      {
        c.width = 640;
        c.height = 480;
      },
      "camera_info is 640x480", kError, kSkip);
}

TEST(BadInput, NoUsableDepth)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const float metres : { nan, inf, -inf, 0.0f, 60.0f })
    expectDepthCaseSafe(
        "32FC1 " + std::to_string(metres),
        [metres](sensor_msgs::Image& i, sensor_msgs::CameraInfo&)
        {
          const std_msgs::Header header = i.header;
          i = constantImage32(metres);
          i.header = header;
        },
        "no cell", kWarn);
  expectDepthCaseSafe(
      "16UC1 0",
      [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&)
      {
        const std_msgs::Header header = i.header;
        i = constantImage16(0);
        i.header = header;
      },
      "no cell", kWarn);
  // 1 mm: points at the camera, a metre above the floor; whatever they are, they are not floor.
  expectDepthCaseSafe(
      "16UC1 1 mm",
      [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&)
      {
        const std_msgs::Header header = i.header;
        i = constantImage16(1);
        i.header = header;
      },
      "");
}

TEST(BadInput, TimeStampsAndFrames)
{
  expectDepthCaseSafe(
      "backwards",
      [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&)
      {
        // Older than the last good frame (sent just before) from the first on.
        static ros::Time first = ros::Time::now() - ros::Duration(0.9);
        static int n = 0;
        i.header.stamp = first - ros::Duration(0.01 * ++n);  // each older than the one before
      },
      "backwards");
  expectDepthCaseSafe(
      "old",
      [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.header.stamp = ros::Time::now() - ros::Duration(5.0); },
      "s old");
  expectDepthCaseSafe(
      "future",
      [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.header.stamp = ros::Time::now() + ros::Duration(5.0); },
      "future");
  expectDepthCaseSafe(
      "zero stamp", [](sensor_msgs::Image& i, sensor_msgs::CameraInfo&) { i.header.stamp = ros::Time(); },
      "no time stamp");
  expectDepthCaseSafe(
      "unknown frame",
      [](sensor_msgs::Image& i, sensor_msgs::CameraInfo& c)
      { i.header.frame_id = c.header.frame_id = "no_such_frame"; },
      "no transform");
}

TEST(BadInput, Clouds)
{
  // The oracle can fail: an organized floor cloud is classified.
  ASSERT_GT(Rig::maxDrivable(rig->mapsFor(rig->sendGoodCloudsUntilClassified(), true)), 500);
  struct Case
  {
    const char* what;
    std::function<void(sensor_msgs::PointCloud2&)> make;
    const char* reason;
    int level;
  };
  const std::vector<Case> cases = {
    { "unorganized",
      [](sensor_msgs::PointCloud2& c)
      {
        const std_msgs::Header header = c.header;
        c = cloudOf(goodImage(), 1);  // the same points in one row
        c.header = header;
      },
      "not organized", kError },
    { "no xyz", [](sensor_msgs::PointCloud2& c) { c.fields[2].name = "intensity"; }, "no float32", kError },
    { "truncated", [](sensor_msgs::PointCloud2& c) { c.data.resize(c.data.size() / 3); }, "need", kError },
    { "empty",
      [](sensor_msgs::PointCloud2& c)
      {
        const std_msgs::Header header = c.header;
        c = sensor_msgs::PointCloud2();
        c.header = header;
      },
      "no float32", kError },
    { "all NaN",
      [](sensor_msgs::PointCloud2& c)
      {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        for (std::size_t i = 0; i + 4 <= c.data.size(); i += 4)
          std::memcpy(&c.data[i], &nan, 4);
      },
      "no cell", kWarn },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.what);
    const std::size_t since = freshStatuses("floor_classifier_cloud", c.reason, true);
    const auto diagnosed = [&] { return rig->reported("floor_classifier_cloud", c.level, c.reason, since); };
    const std::set<ros::Time> bad =
        rig->sendCloudsUntil([&](const std::set<ros::Time>& sent)
                             { return Rig::answered(rig->mapsFor(sent, true)) >= kMinBadAnswers && diagnosed(); },
                             kCaseTimeoutS, c.make);
    const std::set<ros::Time> good = rig->sendGoodCloudsUntilClassified();
    const Rig::Maps maps = rig->mapsFor(bad, true);
    EXPECT_GE(Rig::answered(maps), 3);
    EXPECT_EQ(Rig::maxDrivable(maps), 0);
    EXPECT_TRUE(diagnosed()) << rig->lastStatus("floor_classifier_cloud");
    EXPECT_GT(Rig::maxDrivable(rig->mapsFor(good, true)), 500) << "not classified again";
  }
}

TEST(Faults, CameraStopsAndComesBack)
{
  const std::set<ros::Time> good = rig->sendGoodUntilClassified();
  ASSERT_GT(Rig::maxDrivable(rig->mapsFor(good)), 500);
  const ros::Time last_frame = *good.rbegin();
  const std::size_t since = rig->statusCount();
  // Silence: within ~stale_timeout (1 s) an all-unknown map, stamped after the last frame.
  bool unknown_map = waitFor(
      [&]
      {
        const Rig::Maps maps = rig->allMaps();
        return !maps.empty() && maps.rbegin()->first > last_frame && maps.rbegin()->second.drivable == 0 &&
               maps.rbegin()->second.cells > 0;
      },
      3.0);
  EXPECT_TRUE(unknown_map) << "no all-unknown map within 3 s of the camera stopping (timeout 1 s)";
  if (unknown_map)
  {
    const ros::Time stale_stamp = rig->allMaps().rbegin()->first;
    EXPECT_GE((stale_stamp - last_frame).toSec(), 0.9);  // not before the timeout either
  }
  EXPECT_TRUE(waitFor([&] { return rig->reported("floor_classifier", kError, "stale", since); }, 4.0))
      << rig->lastStatus("floor_classifier");
  // The camera comes back: classified again.
  const std::set<ros::Time> back = rig->sendGoodUntilClassified();
  EXPECT_GT(Rig::maxDrivable(rig->mapsFor(back)), 500);
}

TEST(BadInput, CalibrationFilesMissingCorruptOtherVersion)
{
  EXPECT_TRUE(waitFor([] { return rig->reported("calibration_missing", kError, "not calibrated", 0); }, 5.0))
      << rig->lastStatus("calibration_missing");
  EXPECT_TRUE(waitFor([] { return rig->reported("calibration_corrupt", kError, "calibration file", 0); }, 5.0))
      << rig->lastStatus("calibration_corrupt");
  EXPECT_TRUE(waitFor([] { return rig->reported("calibration_version2", kError, "version 2", 0); }, 5.0))
      << rig->lastStatus("calibration_version2");
  // And none of them published a camera pose: the rig's tf listener has heard every transform since the start
  // (this node's own calibration among them).
  ASSERT_TRUE(rig->tf_buffer_.canTransform("base_footprint", "camera_depth_optical_frame", ros::Time(0)));
  for (const char* frame : { "calibration_missing_frame", "calibration_corrupt_frame", "calibration_version2_frame" })
    EXPECT_FALSE(rig->tf_buffer_.canTransform("base_footprint", frame, ros::Time(0))) << frame;
}

TEST(BadInput, ErrorsAreThrottledAndTheManagerIsAlive)
{
  // Hundreds of bad frames, two classifiers, one log site each throttled to one message per 5 s.
  const double elapsed_s = (ros::WallTime::now() - test_start).toSec();
  EXPECT_GE(rig->unknownErrorsLogged(), 2);
  EXPECT_LE(rig->unknownErrorsLogged(), 2 * (static_cast<int>(elapsed_s / 5.0) + 2));
  std::vector<std::string> nodes;
  ASSERT_TRUE(ros::master::getNodes(nodes));
  EXPECT_NE(std::find(nodes.begin(), nodes.end(), "/camera/manager"), nodes.end());
  // Still answering.
  const std::set<ros::Time> good = rig->sendGoodUntilClassified();
  EXPECT_GT(Rig::maxDrivable(rig->mapsFor(good)), 500);
}

}  // namespace floor_features

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bad_input_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  floor_features::Rig rig;
  floor_features::rig = &rig;
  // The classifiers subscribe lazily, when they see our costmap subscriptions.
  if (!floor_features::test::waitFor([&] { return rig.connected(); }, 30.0))
    ROS_ERROR("the classifiers have not subscribed to this node's frames after 30 s");
  return RUN_ALL_TESTS();
}
