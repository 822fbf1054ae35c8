// floor_features/floor_classifier: depth frames (or an organized cloud) + the calibration's tf -> a classified
// grid in base_footprint: ~grid_map (grid_map-compatible), ~costmap, ~class_image, ~cloud. Each output is
// computed only while someone subscribes; without subscribers the inputs are not even subscribed.
// No fresh frame for ~stale_timeout: everything unknown.
// With an IMU on `imu`: slopes, ramps and cross slopes are measured against gravity (the robot's tilt
// now against gravity at the calibration), so a ramp under the robot is a ramp; the grid stays in base_footprint.
// The robot standing on a cross slope beyond max_cross_slope is an error in diagnostics. A calibration with a fault (a
// knocked camera) on ~plane: everything unknown until it is redone. An IMU that stops: classified relative to the
// robot, and said.
#include "floor_features/FloorPlane.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/robot_tilt.h"
#include "floor_features/ros/calibration_outputs.h"
#include "floor_features/ros/classifier_input_state.h"
#include "floor_features/ros/conversions.h"
#include "floor_features/ros/depth_image_input.h"
#include "floor_features/ros/diagnostics_timer.h"
#include "floor_features/ros/grid_conversions.h"
#include "floor_features/ros/imu_input.h"
#include "floor_features/ros/latest_intrinsics.h"
#include "floor_features/ros/log_throttle.h"
#include "floor_features/ros/reconfigure.h"
#include "floor_features/ros/startup_wait.h"
#include "floor_features/ros/topic_wait.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace floor_features
{
class FloorClassifierNodelet : public nodelet::Nodelet
{
public:
  ~FloorClassifierNodelet() override
  {
    // Members die in reverse order of declaration, but callbacks can still run until their sources are shut
    // down: an onDepth in flight would use the tf buffer destroyed before its subscriber. So first stop
    // everything that calls back (shutdown() waits for a callback in progress), then let the members go.
    {
      std::lock_guard<std::mutex> lock(connect_mutex_);
      shutting_down_ = true;  // a connect callback in flight must not subscribe again
    }
    stale_timer_.stop();
    input_wait_timer_.stop();
    diagnostics_timer_.stop();
    grid_map_pub_.shutdown();
    costmap_pub_.shutdown();
    class_image_pub_.shutdown();
    cloud_pub_.shutdown();
    depth_sub_.shutdown();
    info_sub_.shutdown();
    cloud_sub_.shutdown();
    plane_sub_.shutdown();
    imu_.shutdown();
    reconfigure_.reset();
    tf_listener_.reset();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.param<std::string>("input", input_, "depth");
    pnh.param<std::string>("base_frame", base_frame_, "base_footprint");
    pnh.param("tf_timeout", tf_timeout_s_, 0.1);
    pnh.param<std::string>("image_transport", image_transport_, "raw");
    if (input_ != "depth" && input_ != "cloud")
    {
      NODELET_ERROR("~input must be 'depth' or 'cloud', not '%s'; using 'depth'", input_.c_str());
      input_ = "depth";
    }
    tf_buffer_.reset(new tf2_ros::Buffer);
    tf_listener_.reset(new tf2_ros::TransformListener(*tf_buffer_, nh));

    // The first configuration comes from the parameter server through dynamic_reconfigure.
    std::atomic_store(&params_, std::make_shared<const ClassifierParams>());
    reconfigure_.reset(new dynamic_reconfigure::Server<ClassifierConfig>(reconfigure_mutex_, pnh));
    reconfigure_->setCallback([this](ClassifierConfig& config, uint32_t level) { reconfigure(config, level); });
    classifier_.reset(new FloorClassifier(*std::atomic_load(&params_)));
    // The calibration's latched ~plane carries the noise model it measured on the floor (sensor_profile
    // auto and measured use it). Not lazy: one small latched message. The launch files remap plane to
    // floor_calibration/plane.
    plane_sub_ = nh.subscribe("plane", 1, &FloorClassifierNodelet::onPlane, this);
    GravityEstimatorParams imu_params;
    pnh.param("imu_timeout", imu_params.imu_timeout_s, imu_params.imu_timeout_s);
    imu_.start(nh, imu_params, tf_buffer_.get());

    diagnostics_.reset(new diagnostic_updater::Updater(nh, pnh, getName()));
    diagnostics_->setHardwareID("floor classifier");
    diagnostics_->add("classifier", this, &FloorClassifierNodelet::diagnose);
    diagnostics_timer_ = diagnosticsTimer(nh, *diagnostics_);

    std::lock_guard<std::mutex> lock(connect_mutex_);
    ros::SubscriberStatusCallback connection = boost::bind(&FloorClassifierNodelet::connectCallback, this);
    grid_map_pub_ = pnh.advertise<GridMap>("grid_map", 1, connection, connection);
    costmap_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, connection, connection);
    class_image_pub_ = pnh.advertise<sensor_msgs::Image>("class_image", 1, connection, connection);
    cloud_pub_ = pnh.advertise<sensor_msgs::PointCloud2>("cloud", 1, connection, connection);
    // Wall time: with /use_sim_time a paused or stopped clock must not stop the check that the camera stopped.
    stale_timer_ = nh.createWallTimer(ros::WallDuration(0.05), &FloorClassifierNodelet::checkStale, this);
    input_wait_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &FloorClassifierNodelet::checkInputWait, this);
  }

  bool anySubscriber() const
  {
    return grid_map_pub_.getNumSubscribers() > 0 || costmap_pub_.getNumSubscribers() > 0 ||
           class_image_pub_.getNumSubscribers() > 0 || cloud_pub_.getNumSubscribers() > 0;
  }

  // Lazy inputs (depth_image_proc's pattern): subscribe with the first output subscriber, drop with the last.
  void connectCallback()
  {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    ros::NodeHandle& nh = getNodeHandle();
    if (shutting_down_)
      return;
    if (!anySubscriber())
    {
      depth_sub_.shutdown();
      info_sub_.shutdown();
      cloud_sub_.shutdown();
      input_wait_.unsubscribed();
      return;
    }
    const double now_s = ros::WallTime::now().toSec();
    if (input_ == "depth" && !depth_sub_.subscribed())
    {
      info_sub_ = nh.subscribe("depth/camera_info", 2, &FloorClassifierNodelet::onCameraInfo, this);
      intrinsics_.setTopic(info_sub_.getTopic());
      std::string error;
      depth_sub_.subscribe(nh, getPrivateNodeHandle(), "depth/image_raw", image_transport_, 2,
                           boost::bind(&FloorClassifierNodelet::onDepth, this, boost::placeholders::_1), &error);
      if (!error.empty())
        NODELET_ERROR("%s", error.c_str());
      input_wait_.subscribed(depth_sub_.topic(),
                             "all cells unknown until frames come; is the camera driver running and publishing "
                             "there? (launch args driver, depth_topic, image_transport)",
                             now_s);
    }
    else if (input_ == "cloud" && !cloud_sub_)
    {
      cloud_sub_ = nh.subscribe("points", 2, &FloorClassifierNodelet::onCloud, this);
      input_wait_.subscribed(cloud_sub_.getTopic(),
                             "all cells unknown until clouds come; is something publishing organized clouds there? "
                             "(launch args input, points_topic)",
                             now_s);
    }
  }

  // An input topic nothing arrives on is said with its name (TopicWait), not left as a quiet blind pipeline.
  void checkInputWait(const ros::WallTimerEvent&)
  {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    const int publishers =
        input_ == "depth" ? depth_sub_.publishers() : static_cast<int>(cloud_sub_.getNumPublishers());
    const std::string warning = input_wait_.check(ros::WallTime::now().toSec(), publishers);
    if (!warning.empty())
      NODELET_WARN("%s", warning.c_str());
  }

  // Builds a whole new parameter set and swaps it in: a frame sees one configuration, never half of one.
  void reconfigure(ClassifierConfig& config, uint32_t /*level*/)
  {
    const ClassifierParams params = classifierParamsFromConfig(config, *std::atomic_load(&params_));
    const std::string why = params.validate();
    if (!why.empty())
    {
      NODELET_ERROR("reconfigure refused, keeping the previous parameters: %s", why.c_str());
      return;
    }
    std::atomic_store(&params_, std::make_shared<const ClassifierParams>(params));
    stale_timeout_s_ = config.stale_timeout;
  }

  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) { intrinsics_.update(*info); }

  // The measured noise model into the parameters, swapped in whole as reconfigure does (under its lock, so
  // neither overwrites the other's change).
  void onPlane(const FloorPlane::ConstPtr& plane)
  {
    {
      std::lock_guard<std::mutex> frame_lock(frame_mutex_);
      calibration_fault_ = plane->fault;
      gravity_reference_ = Eigen::Vector3d(plane->gravity_up[0], plane->gravity_up[1], plane->gravity_up[2]);
    }
    if (!plane->fault.empty())
      NODELET_ERROR("the calibration has a fault, all cells unknown until it is redone: %s", plane->fault.c_str());
    boost::recursive_mutex::scoped_lock lock(reconfigure_mutex_);
    ClassifierParams params = *std::atomic_load(&params_);
    params.noise.measured_noise = noiseFromMessage(*plane);
    const std::string why = params.validate();
    if (!why.empty())
    {
      NODELET_ERROR("the calibration's noise model is unusable, keeping the previous one: %s", why.c_str());
      return;
    }
    NODELET_INFO("noise model %s (%s)", sensorProfileName(resolvedSensorProfile(params.noise)),
                 sensorProfileWhy(params.noise, "~plane").c_str());
    std::atomic_store(&params_, std::make_shared<const ClassifierParams>(params));
    plane_received_ = true;
  }

  void onDepth(const sensor_msgs::Image::ConstPtr& image)
  {
    input_wait_.received();
    std::lock_guard<std::mutex> lock(frame_mutex_);
    std::string why = countFrameLocked(image->header);
    last_input_address_ = reinterpret_cast<std::uintptr_t>(image.get());
    DepthImageView view;
    CameraIntrinsics intrinsics;
    bool no_camera_info_yet = false;
    Eigen::Isometry3d base_from_camera;
    if (!why.empty())
    {
      // the time stamp alone disqualifies the frame
    }
    else if (!intrinsics_.get(intrinsics, &why, &no_camera_info_yet))
    {
      // why says which: none received (the normal start-up), or the latest refused (a fault)
      input_state_.cameraInfoMissing(no_camera_info_yet);
    }
    else if (!depthViewFromImage(*image, view, &why))
      why = "bad depth frame: " + why;
    else if (intrinsics.width != view.width || intrinsics.height != view.height)
      why = "camera_info is " + std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height) +
            ", the depth image " + std::to_string(view.width) + "x" + std::to_string(view.height);
    else
      cameraPoseLocked(image->header, base_from_camera, why);
    if (!why.empty())
    {
      publishUnknownLocked(image->header.stamp, why);
      return;
    }
    last_fx_px_ = intrinsics.fx;
    classifyAndPublishLocked([&]() -> const ClassifiedGrid&
                             { return classifier_->classify(view, intrinsics, base_from_camera, tiltLocked()); },
                             image->header.stamp);
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg)
  {
    input_wait_.received();
    std::lock_guard<std::mutex> lock(frame_mutex_);
    std::string why = countFrameLocked(msg->header);
    last_input_address_ = reinterpret_cast<std::uintptr_t>(msg.get());
    Eigen::Isometry3d base_from_camera;
    if (!why.empty())
    {
      // the time stamp alone disqualifies the frame
    }
    else if (!cloudFromPointCloud2(*msg, cloud_, &why))
      why = "bad cloud: " + why;
    else if (!cloud_.isOrganized())
      why = "the cloud is not organized (height " + std::to_string(cloud_.height) + ")";
    else
      cameraPoseLocked(msg->header, base_from_camera, why);
    if (!why.empty())
    {
      publishUnknownLocked(msg->header.stamp, why);
      return;
    }
    classifyAndPublishLocked([&]() -> const ClassifiedGrid&
                             { return classifier_->classify(cloud_, base_from_camera, tiltLocked()); },
                             msg->header.stamp);
  }

  // A classifier that throws (e.g. no memory for a reconfigured grid) must not take the manager down with it:
  // an exception out of a callback terminates the process, and with it every nodelet in it.
  template <typename Classify>
  void classifyAndPublishLocked(const Classify& classify, const ros::Time& stamp)
  {
    const ClassifiedGrid* grid = nullptr;
    try
    {
      applyParamsLocked();
      grid = &classify();
    }
    catch (const std::exception& e)
    {
      publishUnknownLocked(stamp, std::string("classification failed: ") + e.what());
      return;
    }
    // A frame whose every pixel is no return, out of range or outside the grid is no error of the input's
    // format, but the user must hear that the map is blind.
    const bool no_known_cell = grid->class_counts[static_cast<int>(FloorClass::kUnknown)] == grid->classes.size();
    input_state_.classified(no_known_cell);
    if (no_known_cell)
      if (log_throttle_.pass("empty", 5.0))
        NODELET_WARN("no cell of the frame has data (no return, out of range or off the grid): all cells unknown");
    publishLocked(*grid, stamp);
  }

  /// The camera's pose for this frame: the calibration's tf, refused while the calibration has a fault; while the
  /// IMU is fresh, the robot's tilt for it (tiltLocked()).
  bool cameraPoseLocked(const std_msgs::Header& header, Eigen::Isometry3d& base_from_camera, std::string& why)
  {
    if (!lookupCamera(header, base_from_camera, why))
      return false;
    if (!calibration_fault_.empty())
    {
      why = "the calibration does not hold: " + calibration_fault_;
      return false;
    }
    imu_.setCameraFrame(header.frame_id);
    const ImuInput::State imu = imu_.state(header.stamp);
    imu_lost_ = imu.received && !imu.fresh;
    imu_in_use_ = imu.fresh && !imu.up.isZero();
    if (imu_lost_ && log_throttle_.pass("imu lost", 5.0))
      NODELET_WARN("%s: classifying relative to the robot, not to gravity", imu.not_at_rest.c_str());
    if (!imu_in_use_)
      return true;
    tilt_ = robotTilt(base_from_camera, imu.up, gravity_reference_);
    imu_in_use_ = std::isfinite(tilt_.angle_rad);
    return true;
  }

  /// Slopes against gravity while the IMU gives a tilt, else relative to the robot's floor (null).
  const RobotTilt* tiltLocked() const { return imu_in_use_ ? &tilt_ : nullptr; }

  bool lookupCamera(const std_msgs::Header& header, Eigen::Isometry3d& base_from_camera, std::string& why)
  {
    try
    {
      // The calibration is a static transform: the latest is the one. Before the first, a frame does not wait for it:
      // it comes when the calibration is done, seconds away, and a callback blocked each frame until then would
      // queue the frames behind it (the first maps after the calibration late by the wait).
      const double timeout_s = input_state_.hadTransform() ? tf_timeout_s_ : 0.0;
      base_from_camera = tf2::transformToEigen(
          tf_buffer_->lookupTransform(base_frame_, header.frame_id, ros::Time(0), ros::Duration(timeout_s)));
      input_state_.transformFound();
      return true;
    }
    catch (const tf2::TransformException& e)
    {
      why = "no transform " + base_frame_ + " <- " + header.frame_id + " (is the camera calibrated?): " + e.what();
      input_state_.transformMissing();  // before the first: expected at start-up, said apart (publishUnknownLocked)
      return false;
    }
  }

  void applyParamsLocked()
  {
    std::shared_ptr<const ClassifierParams> params = std::atomic_load(&params_);
    if (params != applied_params_)
    {
      classifier_->setParams(*params);
      applied_params_ = params;
    }
  }

  // Counts the frame; empty when its stamp is usable, else why it is refused (ClassifierInputState::countFrame).
  std::string countFrameLocked(const std_msgs::Header& header)
  {
    return input_state_.countFrame(header, ros::Time::now(), ros::WallTime::now(), stale_timeout_s_);
  }

  void publishUnknownLocked(const ros::Time& stamp, const std::string& why)
  {
    const ClassifierInputState::Wait waiting = input_state_.refuse(why);
    StartupWait* wait = waiting == ClassifierInputState::Wait::kCameraInfo    ? &camera_info_wait_
                        : waiting == ClassifierInputState::Wait::kCalibration ? &calibration_wait_
                                                                              : nullptr;
    if (wait)
    {
      // The normal start: the first camera_info or the calibration's first result is not in yet. Said once, and
      // as a warning only when it lasts unusually long (the calibration itself reports why it refuses).
      const StartupWait::Say say = wait->tick();
      if (say == StartupWait::Say::kInfo)
        NODELET_INFO("%s: all cells unknown until it comes",
                     wait == &camera_info_wait_ ? "waiting for the first camera_info"
                                                : "waiting for the camera's calibration (no transform yet)");
      else if (say == StartupWait::Say::kWarn)
        NODELET_WARN("still waiting after %.0f s (%s); publishing all cells unknown", wait->waitedS(), why.c_str());
    }
    else if (log_throttle_.pass("refused", 5.0))
      NODELET_ERROR("%s; publishing all cells unknown", why.c_str());
    publishUnknownGridLocked(stamp);
  }

  void publishUnknownGridLocked(const ros::Time& stamp)
  {
    try
    {
      applyParamsLocked();
      publishLocked(classifier_->unknownGrid(), stamp, false);
    }
    catch (const std::exception& e)
    {
      // Not even an unknown grid: consumers keep their last map, so say so loudly and often.
      if (log_throttle_.pass("publish", 1.0))
        NODELET_ERROR("cannot publish the all-unknown grid: %s", e.what());
    }
  }

  void publishLocked(const ClassifiedGrid& grid, const ros::Time& stamp, bool good = true)
  {
    if (good)
    {
      last_times_ = grid.times;
      last_counts_ = grid.class_counts;
    }
    std_msgs::Header header;
    header.stamp = stamp;
    header.frame_id = base_frame_;
    if (grid_map_pub_.getNumSubscribers() > 0)
      grid_map_pub_.publish(toGridMapMessage(grid, header));
    if (costmap_pub_.getNumSubscribers() > 0)
      costmap_pub_.publish(toOccupancyGrid(grid, header));
    if (class_image_pub_.getNumSubscribers() > 0)
      class_image_pub_.publish(toClassImage(grid, header));
    if (cloud_pub_.getNumSubscribers() > 0)
      cloud_pub_.publish(toClassCloud(grid, header));
    if (good && !stamp.isZero())
    {
      latencies_ms_.push_back((ros::Time::now() - stamp).toSec() * 1000.0);
      if (latencies_ms_.size() > 300)
        latencies_ms_.erase(latencies_ms_.begin(), latencies_ms_.begin() + 150);
    }
  }

  // A camera that stops must not leave an old map looking fresh.
  void checkStale(const ros::WallTimerEvent&)
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    double since_s = 0.0;
    if (!input_state_.becameStale(ros::WallTime::now(), stale_timeout_s_, anySubscriber(), since_s))
      return;
    NODELET_WARN("no frame for %.2f s: publishing all cells unknown", since_s);
    publishUnknownGridLocked(ros::Time::now());
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    const double max_cross_slope_rad = std::atomic_load(&params_)->ramps.max_cross_slope_rad;
    const ClassifierInputState::Summary summary =
        input_state_.summary(tiltLocked(), max_cross_slope_rad, imu_lost_, anySubscriber());
    status.summary(summary.level, summary.message);
    {
      const std::shared_ptr<const ClassifierParams> params = std::atomic_load(&params_);
      const DepthNoiseModel noise = resolvePixelNoise(params->noise, last_fx_px_);
      std::ostringstream model;
      // The profile in use first, then its numbers and why it is the one (auto: whether ~plane carries a model).
      model << sensorProfileName(resolvedSensorProfile(params->noise)) << ": sigma_z = " << noise.a_m * 1000.0
            << " mm + " << noise.b_per_m << " z^2, patch " << noise.correlation_px << " px ("
            << sensorProfileWhy(params->noise, plane_received_ ? "~plane" : "~plane (none yet)") << ")";
      status.add("noise model", model.str());
    }
    if (imu_in_use_)
    {
      status.add("gravity", "in use: slopes against gravity");
      status.add("robot pitch [deg]", tilt_.pitch_rad * 180.0 / M_PI);
      status.add("robot roll [deg]", tilt_.roll_rad * 180.0 / M_PI);
    }
    else
      status.add("gravity", imu_lost_ ? "IMU lost" : "no IMU on " + imu_.topic());
    const ClassifierInputState::Counts& counts = input_state_.counts();
    status.add("input topic", input_wait_.topic().empty()
                                  ? std::string("none (no subscribers)")
                                  : input_wait_.topic() + (input_wait_.waiting() ? " (nothing yet)" : ""));
    status.add("frames received", counts.received);
    status.add("frames classified", counts.classified);
    status.add("frames refused", counts.refused);
    status.add("frames dropped (sequence gaps)", counts.dropped);
    status.add("stale events", counts.stale_events);
    status.add("rate [Hz]", static_cast<double>(input_state_.classifiedSinceLastCall()));
    if (!latencies_ms_.empty())
    {
      std::vector<double> sorted = latencies_ms_;
      std::sort(sorted.begin(), sorted.end());
      status.add("latency median [ms]", sorted[sorted.size() / 2]);
      status.add("latency p99 [ms]", sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)]);
    }
    status.add("classify time [ms]", last_times_.total_ms);
    // In one manager this is the address of the publisher's own message: zero copy (rostest checks it).
    status.add("last input address", std::to_string(last_input_address_));
    for (int c = 0; c < kNumFloorClasses; ++c)
      status.add(std::string("cells ") + floorClassName(static_cast<FloorClass>(c)), last_counts_[c]);
  }

  std::string input_;
  std::string image_transport_;  // ~image_transport: the depth images' transport (raw: zero copy)
  std::string base_frame_;
  double tf_timeout_s_ = 0.1;
  std::atomic<double> stale_timeout_s_ { 0.5 };

  std::shared_ptr<const ClassifierParams> params_;  // swapped whole by reconfigure (atomic_store/atomic_load)
  std::shared_ptr<const ClassifierParams> applied_params_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ClassifierConfig>> reconfigure_;

  std::mutex frame_mutex_;  // the classifier and the statistics
  std::unique_ptr<FloorClassifier> classifier_;
  LatestIntrinsics intrinsics_;       // its own lock
  LogThrottle log_throttle_;          // its own lock
  ClassifierInputState input_state_;  // (frame_mutex_) frames counted or refused, start-up waits, staleness
  StartupWait camera_info_wait_, calibration_wait_;
  OrganizedCloud cloud_;
  std::uintptr_t last_input_address_ = 0;
  StageTimes last_times_;
  double last_fx_px_ = 0.0;  // of the last depth frame (the D4xx profile's b depends on it)
  std::array<int, kNumFloorClasses> last_counts_ {};
  std::vector<double> latencies_ms_;
  // From the calibration's ~plane and the IMU (frame_mutex_).
  std::string calibration_fault_;
  std::atomic<bool> plane_received_ { false };  ///< a ~plane arrived (its noise model is in params_)
  Eigen::Vector3d gravity_reference_ = Eigen::Vector3d::Zero();
  ImuInput imu_;  // its own lock
  bool imu_in_use_ = false;
  bool imu_lost_ = false;
  RobotTilt tilt_;

  std::mutex connect_mutex_;
  bool shutting_down_ = false;  // under connect_mutex_
  ros::Publisher grid_map_pub_;
  ros::Publisher costmap_pub_;
  ros::Publisher class_image_pub_;
  ros::Publisher cloud_pub_;
  TopicWait input_wait_;  // its own lock
  DepthImageInput depth_sub_;
  ros::Subscriber info_sub_;
  ros::Subscriber cloud_sub_;
  ros::Subscriber plane_sub_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::WallTimer stale_timer_;
  ros::WallTimer input_wait_timer_;
  ros::Timer diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace floor_features

PLUGINLIB_EXPORT_CLASS(floor_features::FloorClassifierNodelet, nodelet::Nodelet)
