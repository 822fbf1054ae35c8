// What the calibration nodelet publishes (calibration_outputs.h): where its transform attaches to the camera's tf
// (no chain, one and three levels, a chain arriving later, camera_parent_frame, a chain already on the robot), where
// an IMU's frame hangs, ~plane. A tf2 buffer filled by hand; no master needed.
#include "floor_features/ros/calibration_outputs.h"

#include <gtest/gtest.h>
#include <tf2_eigen/tf2_eigen.h>

namespace floor_features
{
namespace
{
geometry_msgs::TransformStamped edge(const std::string& parent, const std::string& child, const Eigen::Isometry3d& pose)
{
  geometry_msgs::TransformStamped t = tf2::eigenToTransform(pose);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  return t;
}

/// A driver's tree: camera_link -> camera_depth_optical_frame (the optical rotation), camera_link -> camera_imu.
void addCameraTree(tf2_ros::Buffer& tf)
{
  Eigen::Isometry3d link_from_optical = Eigen::Isometry3d::Identity();
  link_from_optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z forward = link x
  link_from_optical.translation() = Eigen::Vector3d(0.0, -0.02, 0.0);
  tf.setTransform(edge("camera_link", "camera_depth_optical_frame", link_from_optical), "test", true);
  tf.setTransform(edge("camera_link", "camera_imu", Eigen::Isometry3d::Identity()), "test", true);
}

const std::string kBase = "base_footprint";
const std::string kOptical = "camera_depth_optical_frame";

/// realsense2_camera's and openni2_launch's chain: camera_link -> camera_depth_frame (the depth module to the side
/// and a little back) -> camera_depth_optical_frame (the optical rotation only).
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
void addDepthToOptical(tf2_ros::Buffer& tf)
{
  tf.setTransform(edge("camera_depth_frame", kOptical, depthFromOptical()), "driver", true);
}
void addLinkToDepth(tf2_ros::Buffer& tf)
{
  tf.setTransform(edge("camera_link", "camera_depth_frame", linkFromDepth()), "driver", true);
}

Eigen::Isometry3d baseFromOptical()
{
  CalibrationResult calibration;
  calibration.plane.normal = Eigen::Vector3d(0.0, -0.766044443118978, -0.642787609686539);
  calibration.plane.d = 1.0;
  return calibration.baseFromCamera();
}

/// What the nodelet does with a decision to publish: remembers it and its link comes back through tf.
void publish(tf2_ros::Buffer& tf, const MountDecision& decision, MountLink& published)
{
  ASSERT_EQ(decision.action, MountAction::kPublish) << decision.why;
  published = decision.link;
  tf.setTransform(mountMessage(decision.link, kBase, ros::Time(1.0))->transforms.at(0), "calibration", true);
}

MountDecision decide(const tf2_ros::Buffer& tf, const MountLink& published, bool may_wait = false,
                     const std::string& parent_frame = "")
{
  return decideMount(readCameraChain(tf, kOptical, kBase), baseFromOptical(), kBase, parent_frame, published, may_wait);
}

std::string parentOf(const tf2_ros::Buffer& tf, const std::string& frame)
{
  std::string parent;
  return tf._getParent(frame, ros::Time(0), parent) ? parent : "(none)";
}

/// base_footprint -> optical frame through tf, whatever the links, is the calibration.
void expectCalibrationThroughTf(const tf2_ros::Buffer& tf)
{
  const Eigen::Isometry3d through_tf = tf2::transformToEigen(tf.lookupTransform(kBase, kOptical, ros::Time(0)));
  EXPECT_TRUE(through_tf.isApprox(baseFromOptical(), 1e-9)) << through_tf.matrix();
}

TEST(MountDecision, NoChainAttachesTheCameraFrameAfterTheWait)
{
  tf2_ros::Buffer tf;
  MountLink published;
  // No parent known yet, still within the wait: try again later.
  EXPECT_EQ(decide(tf, published, true).action, MountAction::kWait);
  const MountDecision decision = decide(tf, published, false);
  ASSERT_EQ(decision.action, MountAction::kPublish);
  EXPECT_EQ(decision.link.child, kOptical);
  EXPECT_TRUE(decision.link.base_from_child.isApprox(baseFromOptical(), 1e-9));
  EXPECT_TRUE(decision.note.empty()) << decision.note;
  EXPECT_EQ(decision.tree, "base_footprint -> camera_depth_optical_frame");
  const tf2_msgs::TFMessagePtr message = mountMessage(decision.link, kBase, ros::Time(5.0));
  ASSERT_EQ(message->transforms.size(), 1u);
  EXPECT_EQ(message->transforms[0].header.frame_id, kBase);
  EXPECT_EQ(message->transforms[0].child_frame_id, kOptical);
  EXPECT_EQ(message->transforms[0].header.stamp, ros::Time(5.0));
  EXPECT_TRUE(tf2::transformToEigen(message->transforms[0]).isApprox(baseFromOptical(), 1e-9));
  // Once published and back from tf: its own link, kept.
  publish(tf, decision, published);
  const MountDecision again = decide(tf, published, true);
  EXPECT_EQ(again.action, MountAction::kKeep) << again.why;
  EXPECT_EQ(again.link.child, kOptical);
  EXPECT_TRUE(again.note.empty()) << again.note;
}

TEST(MountDecision, OneLevelChainAttachesItsParent)
{
  tf2_ros::Buffer tf;
  addCameraTree(tf);
  MountLink published;
  const MountDecision decision = decide(tf, published, true);
  ASSERT_EQ(decision.action, MountAction::kPublish) << decision.why;
  EXPECT_EQ(decision.link.child, "camera_link");
  EXPECT_TRUE(decision.note.empty()) << decision.note;
  publish(tf, decision, published);
  EXPECT_EQ(parentOf(tf, kOptical), "camera_link");
  expectCalibrationThroughTf(tf);
  EXPECT_EQ(decide(tf, published).action, MountAction::kKeep);
}

TEST(MountDecision, ThreeLevelChainAttachesItsTopAndKeepsEveryDriverLink)
{
  tf2_ros::Buffer tf;
  addLinkToDepth(tf);
  addDepthToOptical(tf);
  const CameraChain chain = readCameraChain(tf, kOptical, kBase);
  ASSERT_EQ(chain.links.size(), 2u);
  EXPECT_FALSE(chain.reaches_base);
  EXPECT_EQ(chain.top(), "camera_link");
  EXPECT_EQ(chain.describe(), "camera_link -> camera_depth_frame -> camera_depth_optical_frame");
  MountLink published;
  const MountDecision decision = decide(tf, published, true);
  ASSERT_EQ(decision.action, MountAction::kPublish) << decision.why;
  EXPECT_EQ(decision.link.child, "camera_link");
  EXPECT_EQ(decision.tree, "base_footprint -> camera_link -> camera_depth_frame -> camera_depth_optical_frame");
  // base_from_camera * inverse(top_from_camera), the driver's links composed.
  EXPECT_TRUE(decision.link.base_from_child.isApprox(
      baseFromOptical() * (linkFromDepth() * depthFromOptical()).inverse(), 1e-9));
  publish(tf, decision, published);
  EXPECT_EQ(parentOf(tf, "camera_link"), kBase);
  EXPECT_EQ(parentOf(tf, "camera_depth_frame"), "camera_link");
  EXPECT_EQ(parentOf(tf, kOptical), "camera_depth_frame");
  expectCalibrationThroughTf(tf);
  EXPECT_EQ(decide(tf, published).action, MountAction::kKeep);
  // A new calibration: the same frame, the new pose.
  Eigen::Isometry3d moved = baseFromOptical();
  moved.translation().z() += 0.01;
  const MountDecision recalibrated =
      decideMount(readCameraChain(tf, kOptical, kBase), moved, kBase, "", published, false);
  EXPECT_EQ(recalibrated.action, MountAction::kPublish);
  EXPECT_EQ(recalibrated.link.child, "camera_link");
}

TEST(MountDecision, ChainArrivingAfterTheCalibrationMovesItsLinkToTheNewTop)
{
  tf2_ros::Buffer tf;
  MountLink published;
  publish(tf, decide(tf, published, false), published);  // no driver tf yet: base_footprint -> optical frame
  ASSERT_EQ(published.child, kOptical);
  // The driver's optical link comes first: its parent replaces the calibration's in tf.
  addDepthToOptical(tf);
  EXPECT_EQ(parentOf(tf, kOptical), "camera_depth_frame");
  const MountDecision to_depth = decide(tf, published, false);
  ASSERT_EQ(to_depth.action, MountAction::kPublish) << to_depth.why;
  EXPECT_EQ(to_depth.link.child, "camera_depth_frame");
  EXPECT_TRUE(to_depth.note.empty()) << to_depth.note;  // the optical frame's link was the calibration's own
  publish(tf, to_depth, published);
  expectCalibrationThroughTf(tf);
  // Then camera_link -> camera_depth_frame: the calibration moves up once more.
  addLinkToDepth(tf);
  const MountDecision to_link = decide(tf, published, false);
  ASSERT_EQ(to_link.action, MountAction::kPublish) << to_link.why;
  EXPECT_EQ(to_link.link.child, "camera_link");
  EXPECT_TRUE(to_link.note.empty()) << to_link.note;
  // The whole set it latches now: camera_link only, no stale link to an old frame.
  const tf2_msgs::TFMessagePtr message = mountMessage(to_link.link, kBase, ros::Time(2.0));
  ASSERT_EQ(message->transforms.size(), 1u);
  EXPECT_EQ(message->transforms[0].child_frame_id, "camera_link");
  publish(tf, to_link, published);
  EXPECT_EQ(parentOf(tf, "camera_depth_frame"), "camera_link");
  EXPECT_EQ(parentOf(tf, kOptical), "camera_depth_frame");
  expectCalibrationThroughTf(tf);
  EXPECT_EQ(decide(tf, published, false).action, MountAction::kKeep);
}

TEST(MountDecision, ShrunkChainKeepsWhatIsPublished)
{
  tf2_ros::Buffer tf;
  addLinkToDepth(tf);
  addDepthToOptical(tf);
  MountLink published;
  publish(tf, decide(tf, published, false), published);
  ASSERT_EQ(published.child, "camera_link");
  tf2_ros::Buffer emptied;  // a tf that lost the camera's links
  const MountDecision decision = decide(emptied, published, false);
  EXPECT_EQ(decision.action, MountAction::kWait);
  EXPECT_NE(decision.why.find(kOptical), std::string::npos) << decision.why;
  // Only the optical link known: camera_link, where it is attached, is not in that chain.
  tf2_ros::Buffer partial;
  addDepthToOptical(partial);
  const MountDecision partly = decide(partial, published, false);
  EXPECT_EQ(partly.action, MountAction::kWait);
  EXPECT_NE(partly.why.find("camera_link"), std::string::npos) << partly.why;
}

TEST(MountDecision, ParentFrameOverridesAndMustBeAnAncestor)
{
  tf2_ros::Buffer tf;
  MountLink published;
  // Not (yet) in tf: wait during the start-up wait, then an error that names the frame.
  const MountDecision waiting = decide(tf, published, true, "camera_depth_frame");
  EXPECT_EQ(waiting.action, MountAction::kWait);
  const MountDecision missing = decide(tf, published, false, "camera_depth_frame");
  ASSERT_EQ(missing.action, MountAction::kError);
  EXPECT_NE(missing.why.find("camera_parent_frame camera_depth_frame is not an ancestor"), std::string::npos)
      << missing.why;
  EXPECT_NE(missing.why.find(kOptical), std::string::npos) << missing.why;
  // The driver's chain: the frame asked for is attached, not the top.
  addLinkToDepth(tf);
  addDepthToOptical(tf);
  const MountDecision decision = decide(tf, published, false, "camera_depth_frame");
  ASSERT_EQ(decision.action, MountAction::kPublish) << decision.why;
  EXPECT_EQ(decision.link.child, "camera_depth_frame");
  EXPECT_TRUE(decision.link.base_from_child.isApprox(baseFromOptical() * depthFromOptical().inverse(), 1e-9));
  EXPECT_EQ(decision.tree, "base_footprint -> camera_depth_frame -> camera_depth_optical_frame");
  // It takes camera_link's place as its parent: said.
  EXPECT_NE(decision.note.find("camera_link -> camera_depth_frame"), std::string::npos) << decision.note;
  publish(tf, decision, published);
  expectCalibrationThroughTf(tf);
  EXPECT_EQ(decide(tf, published, false, "camera_depth_frame").action, MountAction::kKeep);
  // A frame that is no ancestor (a frame of the robot, a typo), and the base frame itself: errors naming them.
  const MountDecision typo = decide(tf, published, false, "camera_mount");
  ASSERT_EQ(typo.action, MountAction::kError);
  EXPECT_NE(typo.why.find("camera_mount"), std::string::npos) << typo.why;
  EXPECT_NE(typo.why.find("camera_depth_frame -> camera_depth_optical_frame"), std::string::npos) << typo.why;
  const MountDecision base = decide(tf, published, false, kBase);
  ASSERT_EQ(base.action, MountAction::kError);
  EXPECT_NE(base.why.find(kBase), std::string::npos) << base.why;
  // The camera frame itself may be named: base_footprint -> optical frame.
  tf2_ros::Buffer plain;
  MountLink none;
  const MountDecision itself = decide(plain, none, true, kOptical);
  ASSERT_EQ(itself.action, MountAction::kPublish) << itself.why;
  EXPECT_EQ(itself.link.child, kOptical);
}

TEST(MountDecision, ChainReachingBaseThroughTheRobotKeepsItsParent)
{
  // A robot description already links camera_link to base_footprint; the driver adds the rest.
  tf2_ros::Buffer tf;
  Eigen::Isometry3d described = Eigen::Isometry3d::Identity();
  described.translation() = Eigen::Vector3d(0.3, 0.0, 0.9);
  tf.setTransform(edge(kBase, "camera_link", described), "robot_state_publisher", true);
  addLinkToDepth(tf);
  addDepthToOptical(tf);
  const CameraChain chain = readCameraChain(tf, kOptical, kBase);
  EXPECT_TRUE(chain.reaches_base);
  EXPECT_EQ(chain.top(), "camera_link");
  EXPECT_EQ(chain.describe(), "base_footprint -> camera_link -> camera_depth_frame -> camera_depth_optical_frame");
  MountLink published;
  const MountDecision decision = decide(tf, published, true);
  ASSERT_EQ(decision.action, MountAction::kPublish) << decision.why;
  EXPECT_EQ(decision.link.child, "camera_link");  // the same parent as the description's: one tree
  EXPECT_TRUE(decision.link.base_from_child.isApprox(
      baseFromOptical() * (linkFromDepth() * depthFromOptical()).inverse(), 1e-9));
  EXPECT_EQ(decision.tree, "base_footprint -> camera_link -> camera_depth_frame -> camera_depth_optical_frame");
  EXPECT_NE(decision.note.find("base_footprint -> camera_link from another publisher"), std::string::npos)
      << decision.note;
  publish(tf, decision, published);
  expectCalibrationThroughTf(tf);
  const MountDecision again = decide(tf, published, false);
  EXPECT_EQ(again.action, MountAction::kKeep);
  EXPECT_TRUE(again.note.empty()) << again.note;
  // The description's link coming back later (tf holds its value again) is not the calibration's to chase.
  tf.setTransform(edge(kBase, "camera_link", described), "robot_state_publisher", true);
  EXPECT_EQ(decide(tf, published, false).action, MountAction::kKeep);
}

TEST(MountDecision, LoopingChainIsAnError)
{
  tf2_ros::Buffer tf;
  tf.setTransform(edge("a", kOptical, Eigen::Isometry3d::Identity()), "test", true);
  tf.setTransform(edge("b", "a", Eigen::Isometry3d::Identity()), "test", true);
  tf.setTransform(edge("a", "b", Eigen::Isometry3d::Identity()), "test", true);
  MountLink published;
  const MountDecision decision = decide(tf, published, false);
  EXPECT_EQ(decision.action, MountAction::kError);
  EXPECT_FALSE(decision.why.empty());
}

TEST(FrameOnCamera, TheCamerasImuButNotTheRobots)
{
  tf2_ros::Buffer tf;
  addCameraTree(tf);
  tf.setTransform(edge("base_footprint", "camera_link", Eigen::Isometry3d::Identity()), "test", true);
  tf.setTransform(edge("base_footprint", "base_link", Eigen::Isometry3d::Identity()), "test", true);
  tf.setTransform(edge("base_link", "imu_link", Eigen::Isometry3d::Identity()), "test", true);
  const std::string optical = "camera_depth_optical_frame";
  EXPECT_TRUE(frameOnCamera(tf, optical, optical, "base_footprint"));
  EXPECT_TRUE(frameOnCamera(tf, "", optical, "base_footprint"));  // no frame: taken as the camera's own
  EXPECT_TRUE(frameOnCamera(tf, "camera_imu", optical, "base_footprint"));
  EXPECT_FALSE(frameOnCamera(tf, "imu_link", optical, "base_footprint"));
  EXPECT_FALSE(frameOnCamera(tf, "base_footprint", optical, "base_footprint"));
  EXPECT_FALSE(frameOnCamera(tf, "unknown_frame", optical, "base_footprint"));
}

TEST(FloorPlaneMessage, CarriesTheCalibrationGravityAndFault)
{
  CalibrationResult calibration;
  calibration.plane.normal = Eigen::Vector3d(0.0, -0.766, -0.643).normalized();
  calibration.plane.d = 1.02;
  calibration.pitch_rad = 0.698;
  calibration.height_m = 1.02;
  calibration.frames = 7;
  calibration.stamp_s = 1234.5;
  calibration.noise.measured = true;
  calibration.noise.b_per_m = 0.0016;
  calibration.gravity_used = true;
  calibration.gravity_angle_rad = 0.004;
  const FloorPlanePtr plane = floorPlaneMessage(calibration, "live", Eigen::Vector3d(0.0, -0.77, -0.64), "knocked",
                                                "camera_depth_optical_frame", ros::Time(99.0));
  EXPECT_EQ(plane->header.frame_id, "camera_depth_optical_frame");
  EXPECT_EQ(plane->header.stamp, ros::Time(99.0));
  EXPECT_DOUBLE_EQ(plane->plane[3], 1.02);
  EXPECT_DOUBLE_EQ(plane->plane[1], calibration.plane.normal.y());
  EXPECT_EQ(plane->frames, 7);
  EXPECT_EQ(plane->calibrated, ros::Time(1234.5));
  EXPECT_TRUE(plane->noise_measured);
  EXPECT_DOUBLE_EQ(plane->noise_b, 0.0016);
  EXPECT_TRUE(plane->gravity_used);
  EXPECT_DOUBLE_EQ(plane->gravity_angle, 0.004);
  EXPECT_DOUBLE_EQ(plane->gravity_up[2], -0.64);
  EXPECT_EQ(plane->fault, "knocked");
  EXPECT_EQ(plane->source, "live");
}

TEST(CalibrationOutputs, NoiseModelRoundTripsThroughThePlaneMessage)
{
  DepthNoiseModel noise;
  noise.measured = true;
  noise.a_m = 0.0012;
  noise.b_per_m = 2.3e-3;
  noise.quantisation_per_m = 1.1e-3;
  noise.correlation_px = 7.5;
  FloorPlane plane;
  noiseToMessage(noise, plane);
  const DepthNoiseModel back = noiseFromMessage(plane);
  EXPECT_TRUE(back.measured);
  EXPECT_DOUBLE_EQ(back.a_m, noise.a_m);
  EXPECT_DOUBLE_EQ(back.b_per_m, noise.b_per_m);
  EXPECT_DOUBLE_EQ(back.quantisation_per_m, noise.quantisation_per_m);
  EXPECT_DOUBLE_EQ(back.correlation_px, noise.correlation_px);
  // What the message does not carry is the model's default: the range and samples of the fit, the texture holes.
  EXPECT_EQ(back.samples, 0u);
  EXPECT_DOUBLE_EQ(back.texture_hole_max_m, 0.0);
}

}  // namespace
}  // namespace floor_features
