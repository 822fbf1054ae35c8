// floor_features/floor_classifier: depth frames (or an organized cloud) + the calibration's tf -> a classified
// grid in base_footprint: ~grid_map (grid_map-compatible), ~costmap, ~class_image, ~cloud. Each output is
// computed only while someone subscribes; without subscribers the inputs are not even subscribed.
// No fresh frame for ~stale_timeout: everything unknown.
// With an IMU on `imu` (issue 16): slopes, ramps and cross slopes are measured against gravity (the robot's tilt
// now against gravity at the calibration), so a ramp under the robot is a ramp; the grid stays in base_footprint.
// The robot standing on a cross slope beyond max_cross_slope is an error in diagnostics. A calibration with a fault (a
// knocked camera) on ~plane: everything unknown until it is redone. An IMU that stops: classified relative to the
// robot, and said.
#include "floor_features/FloorPlane.h"
#include "floor_features/classifier/classifier.h"
#include "floor_features/common/robot_tilt.h"
#include "floor_features/ros/conversions.h"
#include "floor_features/ros/grid_conversions.h"
#include "floor_features/ros/imu_input.h"
#include "floor_features/ros/latest_intrinsics.h"
#include "floor_features/ros/log_throttle.h"
#include "floor_features/ros/reconfigure.h"
#include "floor_features/ros/startup_wait.h"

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
#include <iomanip>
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
    // measured uses it). Not lazy: one small latched message. The launch files remap plane to
    // floor_calibration/plane.
    plane_sub_ = nh.subscribe("plane", 1, &FloorClassifierNodelet::onPlane, this);
    GravityEstimatorParams imu_params;
    pnh.param("imu_timeout", imu_params.imu_timeout_s, imu_params.imu_timeout_s);
    imu_.start(nh, imu_params, tf_buffer_.get());

    diagnostics_.reset(new diagnostic_updater::Updater(nh, pnh, getName()));
    diagnostics_->setHardwareID("floor classifier");
    diagnostics_->add("classifier", this, &FloorClassifierNodelet::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_->update(); });

    std::lock_guard<std::mutex> lock(connect_mutex_);
    ros::SubscriberStatusCallback connection = boost::bind(&FloorClassifierNodelet::connectCallback, this);
    grid_map_pub_ = pnh.advertise<GridMap>("grid_map", 1, connection, connection);
    costmap_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, connection, connection);
    class_image_pub_ = pnh.advertise<sensor_msgs::Image>("class_image", 1, connection, connection);
    cloud_pub_ = pnh.advertise<sensor_msgs::PointCloud2>("cloud", 1, connection, connection);
    // Wall time: with /use_sim_time a paused or stopped clock must not stop the check that the camera stopped.
    stale_timer_ = nh.createWallTimer(ros::WallDuration(0.05), &FloorClassifierNodelet::checkStale, this);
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
      return;
    }
    if (input_ == "depth" && !depth_sub_)
    {
      info_sub_ = nh.subscribe("depth/camera_info", 2, &FloorClassifierNodelet::onCameraInfo, this);
      intrinsics_.setTopic(info_sub_.getTopic());
      depth_sub_ = nh.subscribe("depth/image_raw", 2, &FloorClassifierNodelet::onDepth, this);
    }
    else if (input_ == "cloud" && !cloud_sub_)
    {
      cloud_sub_ = nh.subscribe("points", 2, &FloorClassifierNodelet::onCloud, this);
    }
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
    params.noise.measured_noise = DepthNoiseModel();
    params.noise.measured_noise.measured = plane->noise_measured;
    params.noise.measured_noise.a_m = plane->noise_a;
    params.noise.measured_noise.b_per_m = plane->noise_b;
    params.noise.measured_noise.quantisation_per_m = plane->noise_quantisation;
    params.noise.measured_noise.correlation_px = plane->noise_correlation_px;
    const std::string why = params.validate();
    if (!why.empty())
    {
      NODELET_ERROR("the calibration's noise model is unusable, keeping the previous one: %s", why.c_str());
      return;
    }
    if (params.noise.sensor_profile == kSensorMeasured)
      NODELET_INFO("noise model from the calibration: %s",
                   plane->noise_measured ? "measured" : "not measured (default)");
    std::atomic_store(&params_, std::make_shared<const ClassifierParams>(params));
  }

  void onDepth(const sensor_msgs::Image::ConstPtr& image)
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    std::string why = countFrameLocked(image->header);
    last_input_address_ = reinterpret_cast<std::uintptr_t>(image.get());
    DepthImageView view;
    CameraIntrinsics intrinsics;
    Eigen::Isometry3d base_from_camera;
    if (!why.empty())
    {
      // the time stamp alone disqualifies the frame
    }
    else if (!intrinsics_.get(intrinsics, &why))
    {
      // why says which: none received (the normal start-up), or the latest refused (a fault)
      waiting_for_camera_info_ = !intrinsics_.received();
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
    no_known_cell_ = grid->class_counts[static_cast<int>(FloorClass::kUnknown)] == grid->classes.size();
    if (no_known_cell_)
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
      // The calibration is a static transform: the latest is the one.
      base_from_camera = tf2::transformToEigen(
          tf_buffer_->lookupTransform(base_frame_, header.frame_id, ros::Time(0), ros::Duration(tf_timeout_s_)));
      had_transform_ = true;
      return true;
    }
    catch (const tf2::TransformException& e)
    {
      why = "no transform " + base_frame_ + " <- " + header.frame_id + " (is the camera calibrated?): " + e.what();
      if (!had_transform_)
        waiting_for_calibration_ = true;  // expected at start-up: said apart, not as an error (publishUnknownLocked)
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

  // Counts the frame and checks its time stamp; empty when the stamp is usable, else why the frame is refused.
  // A frame is evidence of the floor *now* only if its stamp says so: an old frame (a stuck driver, a slow
  // link), one from the future (clock skew) or one older than its predecessor (a reordered or replayed
  // stream, a clock reset) is refused. After a backward jump the next frame counts again, so a looping bag or
  // a reset clock costs one frame, not the stream.
  std::string countFrameLocked(const std_msgs::Header& header)
  {
    if (frames_received_ > 0 && header.seq > last_seq_ + 1)
      frames_dropped_ += header.seq - last_seq_ - 1;
    const bool backwards = frames_received_ > 0 && header.stamp < last_stamp_;
    const ros::Time previous = last_stamp_;
    last_seq_ = header.seq;
    last_stamp_ = header.stamp;
    last_frame_wall_ = ros::WallTime::now();
    ++frames_received_;
    stale_ = false;
    const double max_age_s = stale_timeout_s_;
    const double age_s = (ros::Time::now() - header.stamp).toSec();
    std::ostringstream why;
    why << std::fixed << std::setprecision(3);
    if (header.stamp.isZero())
      why << "the frame has no time stamp";
    else if (backwards)
      why << "time went backwards on the input (stamp " << header.stamp.toSec() << " s after " << previous.toSec()
          << " s)";
    else if (age_s > max_age_s)
      why << "the frame is " << age_s << " s old, more than ~stale_timeout " << max_age_s << " s";
    else if (age_s < -max_age_s)
      why << "the frame is stamped " << -age_s << " s in the future (clock skew?)";
    return why.str();
  }

  void publishUnknownLocked(const ros::Time& stamp, const std::string& why)
  {
    StartupWait* wait = waiting_for_camera_info_                        ? &camera_info_wait_
                        : (waiting_for_calibration_ && !had_transform_) ? &calibration_wait_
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
    waiting_for_camera_info_ = false;
    waiting_for_calibration_ = false;
    last_error_ = why;
    ++frames_refused_;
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
      last_error_.clear();
      ++frames_classified_;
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
    if (frames_received_ == 0 || stale_ || !anySubscriber())
      return;
    const double since_s = (ros::WallTime::now() - last_frame_wall_).toSec();
    if (since_s < stale_timeout_s_)
      return;
    stale_ = true;
    ++stale_events_;
    NODELET_WARN("no frame for %.2f s: publishing all cells unknown", since_s);
    publishUnknownGridLocked(ros::Time::now());
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    using diagnostic_msgs::DiagnosticStatus;
    const double max_cross_slope_rad = std::atomic_load(&params_)->ramps.max_cross_slope_rad;
    const bool on_cross_slope = imu_in_use_ && std::abs(tilt_.roll_rad) > max_cross_slope_rad;
    if (!last_error_.empty())
      status.summary(DiagnosticStatus::ERROR, last_error_);
    else if (on_cross_slope)
      status.summary(DiagnosticStatus::ERROR,
                     "the robot stands on a cross slope of " + std::to_string(std::abs(tilt_.roll_rad) * 180.0 / M_PI) +
                         " deg, beyond max_cross_slope " + std::to_string(max_cross_slope_rad * 180.0 / M_PI) + " deg");
    else if (stale_)
      status.summary(DiagnosticStatus::ERROR, "stale input: all cells unknown");
    else if (no_known_cell_)
      status.summary(DiagnosticStatus::WARN, "no cell of the last frame has data: all cells unknown");
    else if (imu_lost_)
      status.summary(DiagnosticStatus::WARN, "IMU lost: classifying relative to the robot, not to gravity");
    else if (frames_received_ == 0)
      status.summary(DiagnosticStatus::OK, anySubscriber() ? "waiting for frames" : "idle (no subscribers)");
    else
      status.summary(DiagnosticStatus::OK, "classifying");
    {
      const std::shared_ptr<const ClassifierParams> params = std::atomic_load(&params_);
      const PixelNoise noise = resolvePixelNoise(params->noise, last_fx_px_);
      std::ostringstream model;
      model << sensorProfileName(params->noise.sensor_profile) << ": sigma_z = " << noise.a_m * 1000.0 << " mm + "
            << noise.b_per_m << " z^2, patch " << noise.patch_px << " px"
            << (params->noise.sensor_profile == kSensorMeasured && !params->noise.measured_noise.measured
                    ? " (no measured model yet: the custom fields)"
                    : "");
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
    status.add("frames received", frames_received_);
    status.add("frames classified", frames_classified_);
    status.add("frames refused", frames_refused_);
    status.add("frames dropped (sequence gaps)", frames_dropped_);
    status.add("stale events", stale_events_);
    status.add("rate [Hz]", static_cast<double>(frames_classified_ - classified_at_last_diagnosis_));
    classified_at_last_diagnosis_ = frames_classified_;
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
  std::string base_frame_;
  double tf_timeout_s_ = 0.1;
  std::atomic<double> stale_timeout_s_ { 0.5 };

  std::shared_ptr<const ClassifierParams> params_;  // swapped whole by reconfigure (atomic_store/atomic_load)
  std::shared_ptr<const ClassifierParams> applied_params_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ClassifierConfig>> reconfigure_;

  std::mutex frame_mutex_;  // the classifier and the statistics
  std::unique_ptr<FloorClassifier> classifier_;
  LatestIntrinsics intrinsics_;  // its own lock
  LogThrottle log_throttle_;     // its own lock
  // Start-up (frame_mutex_): no camera_info yet, no calibration yet (once a transform was seen, losing it is a
  // fault: ERROR).
  StartupWait camera_info_wait_, calibration_wait_;
  bool had_transform_ = false;
  bool waiting_for_calibration_ = false;
  bool waiting_for_camera_info_ = false;
  OrganizedCloud cloud_;
  std::string last_error_;
  unsigned long frames_received_ = 0;
  unsigned long frames_classified_ = 0;
  unsigned long classified_at_last_diagnosis_ = 0;
  unsigned long frames_refused_ = 0;
  unsigned long frames_dropped_ = 0;
  unsigned long stale_events_ = 0;
  std::uint32_t last_seq_ = 0;
  std::uintptr_t last_input_address_ = 0;
  ros::Time last_stamp_;
  ros::WallTime last_frame_wall_;
  bool stale_ = false;
  bool no_known_cell_ = false;  // the last classified frame gave all cells unknown
  StageTimes last_times_;
  double last_fx_px_ = 0.0;  // of the last depth frame (the D4xx profile's b depends on it)
  std::array<int, kNumFloorClasses> last_counts_ {};
  std::vector<double> latencies_ms_;
  // From the calibration's ~plane and the IMU (frame_mutex_).
  std::string calibration_fault_;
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
  ros::Subscriber depth_sub_;
  ros::Subscriber info_sub_;
  ros::Subscriber cloud_sub_;
  ros::Subscriber plane_sub_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::WallTimer stale_timer_;
  ros::Timer diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace floor_features

PLUGINLIB_EXPORT_CLASS(floor_features::FloorClassifierNodelet, nodelet::Nodelet)
