// floor_features/floor_calibration with a driver's three-level tf chain, camera_link -> camera_depth_frame ->
// camera_depth_optical_frame, before the calibration (driver_tf.test) or after it (driver_tf_later.test). In both:
// one tree, base_footprint -> camera_link -> camera_depth_frame -> camera_depth_optical_frame, every frame with one
// parent in what the publishers latch (what a listener joining now gets), the driver's links its own, the optical
// frame's pose in base_footprint the calibration's (the scene's height and pitch), and the classifier mapping.
#include "support/rostest_main.h"
#include "support/wait_for.h"

#include <floor_features/FloorPlane.h>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace
{
using floor_features::test::waitFor;

constexpr double kDegToRad = M_PI / 180.0;
// level_floor.yaml: the optical centre 1.0 m above the floor, the optical axis 40 deg below the horizontal, no roll.
constexpr double kSceneHeightM = 1.0;
constexpr double kScenePitchRad = 40.0 * kDegToRad;
constexpr double kHeightToleranceM = 0.02;
constexpr double kAngleToleranceRad = 1.0 * kDegToRad;

const std::string kBase = "base_footprint";
const std::string kLink = "camera_link";
const std::string kDepth = "camera_depth_frame";
const std::string kOptical = "camera_depth_optical_frame";

// The driver's links, as driver_tf.test publishes them.
Eigen::Isometry3d linkFromDepth()
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(-0.004, 0.0175, 0.0);
  return pose;
}
Eigen::Isometry3d depthFromOptical()
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5).toRotationMatrix();
  return pose;
}

geometry_msgs::TransformStamped edge(const std::string& parent, const std::string& child, const Eigen::Isometry3d& pose)
{
  geometry_msgs::TransformStamped transform = tf2::eigenToTransform(pose);
  transform.header.stamp = ros::Time::now();
  transform.header.frame_id = parent;
  transform.child_frame_id = child;
  return transform;
}

/// One parent a publisher latches for a child frame.
struct LatchedParent
{
  std::string publisher;
  std::string parent;
};

/// What every /tf_static publisher latches now (its latest message replaces its previous one), what the calibration
/// ever published, the calibration's ~plane and the classifier's costmaps.
class Observer
{
public:
  explicit Observer(ros::NodeHandle& nh)
  {
    tf_static_sub_ = nh.subscribe("/tf_static", 20, &Observer::onTfStatic, this);
    plane_sub_ = nh.subscribe("/camera/floor_calibration/plane", 5, &Observer::onPlane, this);
    costmap_sub_ = nh.subscribe("/camera/floor_classifier/costmap", 5, &Observer::onCostmap, this);
    diagnostics_sub_ = nh.subscribe("/diagnostics", 50, &Observer::onDiagnostics, this);
  }

  /// The calibration's latest diagnostics value for `key` ("" none yet).
  std::string diagnosticsValue(const std::string& key)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto value = diagnostics_.find(key);
    return value == diagnostics_.end() ? std::string() : value->second;
  }

  /// Every publisher's parent for `child` in what it latches now.
  std::vector<LatchedParent> latchedParents(const std::string& child)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<LatchedParent> parents;
    for (const auto& latched : latched_)
    {
      for (const auto& transform : latched.second.transforms)
      {
        if (transform.child_frame_id == child)
          parents.push_back({ latched.first, transform.header.frame_id });
      }
    }
    return parents;
  }
  /// The one parent latched for `child`, or "(none)" / "(N parents)".
  std::string latchedParent(const std::string& child)
  {
    const std::vector<LatchedParent> parents = latchedParents(child);
    if (parents.size() != 1)
      return parents.empty() ? "(none)" : "(" + std::to_string(parents.size()) + " parents)";
    return parents.front().parent;
  }
  /// Children of base_footprint in every /tf_static message seen so far (the calibration is its only publisher).
  std::vector<std::string> calibrationChildrenEver()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return calibration_children_;
  }
  floor_features::FloorPlane::ConstPtr plane()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return plane_;
  }
  nav_msgs::OccupancyGrid::ConstPtr costmap()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return costmap_;
  }

private:
  void onTfStatic(const ros::MessageEvent<const tf2_msgs::TFMessage>& event)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latched_[event.getPublisherName()] = *event.getConstMessage();
    for (const auto& transform : event.getConstMessage()->transforms)
    {
      if (transform.header.frame_id == kBase)
        calibration_children_.push_back(transform.child_frame_id);
    }
  }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& array)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& status : array->status)
    {
      // diagnostic_updater names a status "<node name without the leading slash>: <task>".
      if (status.name.find("camera/floor_calibration: ") != 0)
        continue;
      diagnostics_.clear();
      for (const auto& kv : status.values)
        diagnostics_[kv.key] = kv.value;
    }
  }
  void onPlane(const floor_features::FloorPlane::ConstPtr& plane)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    plane_ = plane;
  }
  void onCostmap(const nav_msgs::OccupancyGrid::ConstPtr& costmap)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    costmap_ = costmap;
  }

  std::mutex mutex_;
  std::map<std::string, tf2_msgs::TFMessage> latched_;
  std::vector<std::string> calibration_children_;
  floor_features::FloorPlane::ConstPtr plane_;
  nav_msgs::OccupancyGrid::ConstPtr costmap_;
  std::map<std::string, std::string> diagnostics_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber tf_static_sub_;
  ros::Subscriber plane_sub_;
  ros::Subscriber costmap_sub_;
  ros::Subscriber diagnostics_sub_;
};

std::string parentIn(const tf2_ros::Buffer& buffer, const std::string& frame)
{
  std::string parent;
  return buffer._getParent(frame, ros::Time(0), parent) ? parent : "(none)";
}

/// The optical frame's pose in base_footprint: height [m], pitch of the optical axis below the horizontal and roll
/// about it [rad].
struct OpticalPose
{
  double height_m = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
};

OpticalPose opticalPose(const Eigen::Isometry3d& base_from_optical)
{
  OpticalPose pose;
  const Eigen::Vector3d axis = base_from_optical.linear().col(2);
  const Eigen::Vector3d right = base_from_optical.linear().col(0);
  pose.height_m = base_from_optical.translation().z();
  pose.x_m = base_from_optical.translation().x();
  pose.y_m = base_from_optical.translation().y();
  pose.pitch_rad = std::atan2(-axis.z(), std::hypot(axis.x(), axis.y()));
  pose.roll_rad = std::asin(std::max(-1.0, std::min(1.0, -right.z())));
  return pose;
}

/// Known cells of a costmap (not -1) and the floor among them (cost 0).
struct CostmapCells
{
  int known = 0;
  int floor = 0;
  int total = 0;
};

CostmapCells countCells(const nav_msgs::OccupancyGrid& costmap)
{
  CostmapCells cells;
  cells.total = static_cast<int>(costmap.data.size());
  for (const std::int8_t cost : costmap.data)
  {
    cells.known += cost >= 0 ? 1 : 0;
    cells.floor += cost == 0 ? 1 : 0;
  }
  return cells;
}

class DriverTf : public testing::Test
{
protected:
  /// Asserts the one tree in what is latched now and through a listener that joins now, and the calibration's pose.
  void expectOneTree(const char* when)
  {
    // What the publishers latch: every camera frame has one parent, the driver's links are the driver's.
    EXPECT_EQ(observer_.latchedParent(kLink), kBase) << when;
    EXPECT_EQ(observer_.latchedParent(kDepth), kLink) << when;
    EXPECT_EQ(observer_.latchedParent(kOptical), kDepth) << when;

    // A listener joining now resolves base_footprint -> camera_link -> camera_depth_frame -> optical frame.
    tf2_ros::Buffer buffer;
    tf2_ros::TransformListener listener(buffer);
    ASSERT_TRUE(waitFor(
        [&]
        {
          return buffer.canTransform(kBase, kOptical, ros::Time(0)) && parentIn(buffer, kOptical) == kDepth &&
                 parentIn(buffer, kDepth) == kLink && parentIn(buffer, kLink) == kBase;
        },
        10.0))
        << when << ": " << buffer.allFramesAsString();
    std::printf(
        "[driver_tf] %s: parents camera_link <- %s, camera_depth_frame <- %s, camera_depth_optical_frame <- %s\n", when,
        parentIn(buffer, kLink).c_str(), parentIn(buffer, kDepth).c_str(), parentIn(buffer, kOptical).c_str());
    const Eigen::Isometry3d link_from_optical =
        tf2::transformToEigen(buffer.lookupTransform(kLink, kOptical, ros::Time(0)));
    EXPECT_TRUE(link_from_optical.isApprox(linkFromDepth() * depthFromOptical(), 1e-9))
        << when << ": the driver's links changed";
    expectCalibrationPose(tf2::transformToEigen(buffer.lookupTransform(kBase, kOptical, ros::Time(0))), when);
    // The diagnostics say where the calibration is attached.
    const std::string tree = kBase + " -> " + kLink + " -> " + kDepth + " -> " + kOptical;
    EXPECT_TRUE(waitFor([&] { return observer_.diagnosticsValue("tf attached") == tree; }, 10.0))
        << when << ": tf attached = '" << observer_.diagnosticsValue("tf attached") << "'";
  }

  /// base_footprint -> optical frame is the calibration's ~plane, and the scene's truth.
  void expectCalibrationPose(const Eigen::Isometry3d& base_from_optical, const char* when)
  {
    const floor_features::FloorPlane::ConstPtr plane = observer_.plane();
    ASSERT_TRUE(plane) << "no ~plane";
    const OpticalPose pose = opticalPose(base_from_optical);
    std::printf(
        "[driver_tf] %s: base_footprint -> optical: height %.4f m (error %+.1f mm), pitch %.3f deg (error "
        "%+.3f deg), roll %+.3f deg; ~plane height %.4f m, pitch %.3f deg\n",
        when, pose.height_m, (pose.height_m - kSceneHeightM) * 1e3, pose.pitch_rad / kDegToRad,
        (pose.pitch_rad - kScenePitchRad) / kDegToRad, pose.roll_rad / kDegToRad, plane->height,
        plane->pitch / kDegToRad);
    EXPECT_NEAR(pose.x_m, 0.0, 1e-6) << when;
    EXPECT_NEAR(pose.y_m, 0.0, 1e-6) << when;
    EXPECT_NEAR(pose.height_m, plane->height, 1e-6) << when << ": tf is not the calibration";
    EXPECT_NEAR(pose.pitch_rad, plane->pitch, 1e-4) << when << ": tf is not the calibration";
    EXPECT_NEAR(pose.height_m, kSceneHeightM, kHeightToleranceM) << when;
    EXPECT_NEAR(pose.pitch_rad, kScenePitchRad, kAngleToleranceRad) << when;
    EXPECT_NEAR(pose.roll_rad, 0.0, kAngleToleranceRad) << when;
  }

  /// A costmap stamped at or after `since` with the scene's floor known.
  void expectMapping(const ros::Time& since, const char* when)
  {
    nav_msgs::OccupancyGrid::ConstPtr costmap;
    ASSERT_TRUE(waitFor(
        [&]
        {
          costmap = observer_.costmap();
          return costmap && costmap->header.stamp >= since && countCells(*costmap).floor > 0;
        },
        20.0))
        << when << ": no costmap with known cells since " << since;
    const CostmapCells cells = countCells(*costmap);
    std::printf("[driver_tf] %s: costmap %d cells, %d known, %d floor\n", when, cells.total, cells.known, cells.floor);
    EXPECT_EQ(costmap->header.frame_id, kBase);
    // Level floor in view: most known cells are floor, and a good part of the grid is seen.
    EXPECT_GT(cells.known, cells.total / 10) << when;
    EXPECT_GT(cells.floor, cells.known * 9 / 10) << when;
  }

  ros::NodeHandle nh_;
  Observer observer_ { nh_ };
};

TEST_F(DriverTf, OneTreeWhicheverComesFirst)
{
  bool driver_tf_later = false;
  ros::param::get("~driver_tf_later", driver_tf_later);
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> driver;
  if (!driver_tf_later)
  {
    // The driver's chain is up (driver_tf.test publishes it), then the calibration starts.
    tf2_ros::Buffer buffer;
    tf2_ros::TransformListener listener(buffer);
    ASSERT_TRUE(waitFor([&] { return buffer.canTransform(kLink, kOptical, ros::Time(0)); }, 20.0))
        << buffer.allFramesAsString();
    nodelet::NodeletLoad load;
    load.request.name = "/camera/floor_calibration";
    load.request.type = "floor_features/floor_calibration";
    ASSERT_TRUE(ros::service::waitForService("/camera/manager/load_nodelet", ros::Duration(20.0)));
    ASSERT_TRUE(ros::service::call("/camera/manager/load_nodelet", load) && load.response.success);
    ASSERT_TRUE(waitFor([&] { return observer_.plane() && observer_.latchedParent(kLink) == kBase; }, 40.0))
        << "the calibration did not attach camera_link: camera_link <- " << observer_.latchedParent(kLink);
    expectOneTree("driver tf first");
    // It never attached another frame: the driver's links were there before its first transform.
    for (const std::string& child : observer_.calibrationChildrenEver())
      EXPECT_EQ(child, kLink) << "the calibration latched base_footprint -> " << child;
    expectMapping(ros::Time::now(), "driver tf first");
    return;
  }

  // The calibration starts without camera tf: base_footprint -> optical frame.
  ASSERT_TRUE(waitFor([&] { return observer_.plane() && observer_.latchedParent(kOptical) == kBase; }, 40.0))
      << "the calibration did not attach the optical frame: optical <- " << observer_.latchedParent(kOptical);
  {
    tf2_ros::Buffer buffer;
    tf2_ros::TransformListener listener(buffer);
    ASSERT_TRUE(waitFor([&] { return buffer.canTransform(kBase, kOptical, ros::Time(0)); }, 10.0));
    std::printf("[driver_tf] before the driver's tf: camera_depth_optical_frame <- %s\n",
                parentIn(buffer, kOptical).c_str());
    EXPECT_EQ(parentIn(buffer, kOptical), kBase);
    EXPECT_TRUE(waitFor([&] { return observer_.diagnosticsValue("tf attached") == kBase + " -> " + kOptical; }, 10.0))
        << "tf attached = '" << observer_.diagnosticsValue("tf attached") << "'";
    expectCalibrationPose(tf2::transformToEigen(buffer.lookupTransform(kBase, kOptical, ros::Time(0))),
                          "before the driver's tf");
  }
  expectMapping(ros::Time::now(), "before the driver's tf");

  // A driver started late latches its chain; the calibration must move its link to camera_link.
  driver.reset(new tf2_ros::StaticTransformBroadcaster);
  const ros::WallTime driver_published = ros::WallTime::now();
  driver->sendTransform(std::vector<geometry_msgs::TransformStamped> { edge(kLink, kDepth, linkFromDepth()),
                                                                       edge(kDepth, kOptical, depthFromOptical()) });
  ASSERT_TRUE(waitFor([&] { return observer_.latchedParent(kLink) == kBase; }, 20.0))
      << "the calibration did not move its link: camera_link <- " << observer_.latchedParent(kLink);
  std::printf("[driver_tf] the calibration moved its link to camera_link %.0f ms after the driver's tf\n",
              (ros::WallTime::now() - driver_published).toSec() * 1e3);
  // The old base_footprint -> optical frame is no longer latched.
  for (const LatchedParent& latched : observer_.latchedParents(kOptical))
    EXPECT_EQ(latched.parent, kDepth) << latched.publisher << " still latches " << latched.parent << " -> " << kOptical;
  const std::vector<std::string> children = observer_.calibrationChildrenEver();
  ASSERT_GE(children.size(), 2u);
  EXPECT_EQ(children.front(), kOptical);
  EXPECT_EQ(children.back(), kLink);
  expectOneTree("driver tf later");
  expectMapping(ros::Time::now(), "driver tf later");
}

}  // namespace

int main(int argc, char** argv)
{
  return floor_features::test::runRostestNode(argc, argv, "driver_tf");
}
