// floor_features/floor_calibration: finds the floor in depth frames (thesis appendix B, hardened in the core),
// publishes base_footprint -> camera as a tf2 static transform, ~plane, and diagnostics. Runs whether or not
// anyone listens: calibration is asked for (~calibrate) or runs at start-up when no saved one exists.
// With an IMU on `imu` (issue 16): pitch and roll from gravity when the robot is at rest during the calibration's
// frames, and a knocked camera (the live floor moved while gravity says the robot did not tilt) is a fault on
// ~plane, which turns the classifier's cells unknown until the camera is recalibrated.
#include "floor_features/calibration/calibration.h"
#include "floor_features/io/calibration_file.h"
#include "floor_features/common/angles.h"
#include "floor_features/imu/knock_detector.h"
#include "floor_features/ros/calibration_diagnostics.h"
#include "floor_features/ros/calibration_outputs.h"
#include "floor_features/ros/conversions.h"
#include "floor_features/ros/imu_input.h"
#include "floor_features/ros/latest_intrinsics.h"
#include "floor_features/ros/log_throttle.h"
#include "floor_features/ros/reconfigure.h"
#include "floor_features/ros/startup_wait.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/TransformStamped.h>
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <sys/stat.h>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>

namespace floor_features
{
namespace
{
// A driver's camera_link -> optical frame transform may reach the tf listener after our first frame; publishing
// base_footprint -> optical frame before it arrives would give the optical frame two parents, and a static
// transform cannot be taken back. So without a known parent, wait this long after start-up before assuming none.
constexpr double kParentFrameWaitS = 1.5;
// With an IMU, the live floor is compared with the calibration this often [s]: with KnockDetector's two checks in
// a row, a knocked camera is found within 0.2 s and two frames (the issue asks for 1 s); the check costs a plane
// refinement near the calibrated floor, a few ms, ten times a second.
constexpr double kKnockCheckS = 0.1;

std::string describe(const CalibrationResult& r)
{
  std::ostringstream text;
  text.precision(4);
  text << "pitch " << r.pitch_rad * kRadToDeg << " deg, roll " << r.roll_rad * kRadToDeg << " deg, height "
       << r.height_m << " m, rms " << r.rms_m * 1000.0 << " mm, inliers " << r.inlier_fraction * 100.0 << " %, "
       << r.frames << " frames";
  return text.str();
}

bool fileExists(const std::string& path)
{
  struct stat info;
  return !path.empty() && ::stat(path.c_str(), &info) == 0;
}

std::string defaultCalibrationFile()
{
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  const std::string base = ros_home ? ros_home : (home ? std::string(home) + "/.ros" : std::string("/tmp"));
  return base + "/floor_features/calibration.yaml";
}
}  // namespace

class FloorCalibrationNodelet : public nodelet::Nodelet
{
public:
  ~FloorCalibrationNodelet() override
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      shutting_down_ = true;
    }
    done_.notify_all();
    diagnostics_timer_.stop();
    imu_.shutdown();
    calibrate_service_.shutdown();
    if (service_spinner_)
      service_spinner_->stop();  // joins the service thread, released above
  }

private:
  enum class State
  {
    kIdle,        // a calibration is in use (or none, and nobody asked)
    kCollecting,  // accumulating frames for a calibration
  };

  void onInit() override
  {
    ros::NodeHandle& nh = getMTNodeHandle();
    ros::NodeHandle& pnh = getMTPrivateNodeHandle();
    pnh.param<std::string>("input", input_, "depth");
    pnh.param<std::string>("calibration_file", calibration_file_, defaultCalibrationFile());
    pnh.param("auto_calibrate", auto_calibrate_, true);
    bool ignore_saved = false;
    pnh.param("ignore_saved", ignore_saved, false);
    pnh.param<std::string>("base_frame", base_frame_, "base_footprint");
    pnh.param<std::string>("camera_frame", camera_frame_, "");
    pnh.param<std::string>("camera_parent_frame", camera_parent_frame_, "");
    pnh.param("camera_x", offsets_.camera_x_m, 0.0);
    pnh.param("camera_y", offsets_.camera_y_m, 0.0);
    pnh.param("camera_yaw", offsets_.camera_yaw_rad, 0.0);
    pnh.param("drift_check_period", drift_check_period_s_, 5.0);
    pnh.param("calibration_timeout", calibration_timeout_s_, 15.0);
    pnh.param("auto_recalibrate", auto_recalibrate_, false);
    pnh.param("save_calibration", save_calibration_, true);
    if (input_ != "depth" && input_ != "cloud")
    {
      NODELET_ERROR("~input must be 'depth' or 'cloud', not '%s'; using 'depth'", input_.c_str());
      input_ = "depth";
    }

    parent_wait_until_ = ros::WallTime::now() + ros::WallDuration(kParentFrameWaitS);
    tf_buffer_.reset(new tf2_ros::Buffer);
    tf_listener_.reset(new tf2_ros::TransformListener(*tf_buffer_, nh));
    plane_pub_ = pnh.advertise<FloorPlane>("plane", 1, true);
    GravityEstimatorParams imu_params;
    pnh.param("imu_timeout", imu_params.imu_timeout_s, imu_params.imu_timeout_s);
    pnh.param("imu_rest_window", imu_params.rest_window_s, imu_params.rest_window_s);
    imu_.start(nh, imu_params, tf_buffer_.get());

    diagnostics_.reset(new diagnostic_updater::Updater(nh, pnh, getName()));
    diagnostics_->setHardwareID("floor calibration");
    diagnostics_->add("calibration", this, &FloorCalibrationNodelet::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_->update(); });

    reconfigure_.reset(new dynamic_reconfigure::Server<CalibrationConfig>(reconfigure_mutex_, pnh));
    reconfigure_->setCallback([this](CalibrationConfig& config, uint32_t level) { reconfigure(config, level); });

    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!ignore_saved && fileExists(calibration_file_))
      {
        CalibrationResult loaded;
        std::string error;
        if (loadCalibrationYaml(calibration_file_, loaded, &error))
        {
          NODELET_INFO("calibration loaded from %s: %s", calibration_file_.c_str(), describe(loaded).c_str());
          useLocked(loaded, calibration_file_);
        }
        else
        {
          NODELET_ERROR("cannot use the calibration file %s: %s", calibration_file_.c_str(), error.c_str());
          last_refusal_ = "calibration file: " + error;
        }
      }
      if (!calibrated_ && (auto_calibrate_ || ignore_saved))
      {
        NODELET_INFO("no saved calibration%s: calibrating from the first frames",
                     calibration_file_.empty() ? "" : (" at " + calibration_file_).c_str());
        startCollectingLocked();
      }
    }

    // ~calibrate blocks until the frames are in. On the manager's threads that would starve the very depth
    // callbacks it waits for (the manager queues work to busy threads too), so it has a thread of its own.
    ros::NodeHandle service_nh(pnh);
    service_nh.setCallbackQueue(&service_queue_);
    calibrate_service_ = service_nh.advertiseService("calibrate", &FloorCalibrationNodelet::onCalibrate, this);
    service_spinner_.reset(new ros::AsyncSpinner(1, &service_queue_));
    service_spinner_->start();
    if (input_ == "depth")
    {
      info_sub_ = nh.subscribe("depth/camera_info", 2, &FloorCalibrationNodelet::onCameraInfo, this);
      intrinsics_.setTopic(info_sub_.getTopic());
      depth_sub_ = nh.subscribe("depth/image_raw", 2, &FloorCalibrationNodelet::onDepth, this);
    }
    else
    {
      cloud_sub_ = nh.subscribe("points", 2, &FloorCalibrationNodelet::onCloud, this);
    }
  }

  void reconfigure(CalibrationConfig& config, uint32_t /*level*/)
  {
    const CalibrationParams params = calibrationParamsFromConfig(config);
    const std::string why = params.validate();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!why.empty())
    {
      NODELET_ERROR("reconfigure refused, keeping the previous parameters: %s", why.c_str());
      return;
    }
    params_ = params;
    frames_wanted_ = config.frames;
    drift_warn_angle_rad_ = config.drift_warn_angle;
    KnockDetectorParams knock;
    knock.min_floor_drift_rad = drift_warn_angle_rad_;
    if (knock.validate().empty())
      knock_.setParams(knock);
    drift_warn_height_m_ = config.drift_warn_height;
  }

  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) { intrinsics_.update(*info); }

  void onDepth(const sensor_msgs::Image::ConstPtr& image)
  {
    std::string why;
    DepthImageView view;
    CameraIntrinsics intrinsics;
    if (!intrinsics_.get(intrinsics, &why))
    {
      // why says which: none received, or the latest refused
    }
    else if (!depthViewFromImage(*image, view, &why))
      why = "bad depth frame: " + why;
    else if (intrinsics.width != view.width || intrinsics.height != view.height)
      why = "camera_info is " + std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height) +
            ", the depth image " + std::to_string(view.width) + "x" + std::to_string(view.height);
    if (!why.empty())
    {
      rejectFrame(why, !intrinsics_.received());
      return;
    }
    depthToCloud(view, intrinsics, cloud_);
    handleCloud(cloud_, image->header);
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg)
  {
    std::string why;
    if (!cloudFromPointCloud2(*msg, cloud_, &why))
    {
      rejectFrame("bad cloud: " + why);
      return;
    }
    handleCloud(cloud_, msg->header);
  }

  /// `startup`: the first camera_info is not in yet, the normal start (INFO once, WARN if it lasts), not a fault.
  void rejectFrame(const std::string& why, bool startup = false)
  {
    if (startup)
    {
      const StartupWait::Say say = camera_info_wait_.tick();
      if (say == StartupWait::Say::kInfo)
        NODELET_INFO("waiting for the first camera_info (%s)", why.c_str());
      else if (say == StartupWait::Say::kWarn)
        NODELET_WARN("still %s after %.0f s", why.c_str(), camera_info_wait_.waitedS());
    }
    else if (log_throttle_.pass("input", 5.0))
      NODELET_ERROR("%s", why.c_str());
    std::lock_guard<std::mutex> lock(mutex_);
    last_input_error_ = why;
    ++frames_rejected_;
  }

  void handleCloud(const OrganizedCloud& cloud, const std_msgs::Header& header)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_input_error_.clear();
    if (camera_frame_.empty())
      camera_frame_ = header.frame_id;
    imu_.setCameraFrame(camera_frame_);
    if (calibrated_ && !transform_published_)
      publishLocked();
    const ImuInput::State imu = imu_.state(header.stamp);
    if (state_ == State::kCollecting)
    {
      // The frames are in but the IMU has only just begun (its rest window is not full): wait for it to tell
      // rest, half a second at most, rather than calibrate without gravity.
      const bool waiting_for_imu = gravity_collector_.waiting();
      if (calibrator_->frames() < frames_wanted_)
      {
        std::string why;
        if (!calibrator_->addFrame(cloud, &why))
        {
          if (log_throttle_.pass("frame", 5.0))
            NODELET_WARN("frame not usable for calibration: %s", why.c_str());
          ++frames_rejected_;
        }
      }
      collectGravityLocked(imu);
      if (calibrator_->frames() >= frames_wanted_ && !waiting_for_imu)
        finishCollectingLocked(header.stamp);
      return;
    }
    if (!calibrated_)
      return;
    // With a fresh IMU the drift check is the knock check, and runs often; without one, every few seconds.
    const double period_s = imu.fresh ? kKnockCheckS : drift_check_period_s_;
    if (last_drift_check_.isZero() || (header.stamp - last_drift_check_).toSec() >= period_s)
    {
      last_drift_check_ = header.stamp;
      drift_ = checkDrift(current_.plane, cloud, params_);
      if (imu.fresh)
        checkKnockLocked(imu);
    }
  }

  /// While collecting: the IMU's state at this frame, for GravityCollector's rule.
  void collectGravityLocked(const ImuInput::State& imu)
  {
    GravityCollector::Frame frame;
    frame.received = imu.received;
    frame.on_camera = !imu.received || frameOnCamera(*tf_buffer_, imu.frame_id, camera_frame_, base_frame_);
    frame.at_rest = imu.at_rest;
    frame.settling = imu.settling;
    frame.rest_up = imu.rest_up;
    frame.not_at_rest = imu.not_at_rest;
    frame.frame_id = imu.frame_id;
    gravity_collector_.add(frame);
  }

  /// A knocked camera (KnockDetector): the floor against the calibration, gravity against its reading then (the
  /// calibration's plane normal when it had none). A fault on ~plane, and with auto_recalibrate a new calibration.
  void checkKnockLocked(const ImuInput::State& imu)
  {
    if (!drift_.ok || imu.up.isZero() || knock_.knocked())
      return;
    const double gravity_move_rad = angleBetweenVectors(imu.up, gravityReferenceLocked());
    if (!knock_.check(drift_.angle_rad, gravity_move_rad))
      return;
    fault_ = knock_.reason() + "; recalibrate (~calibrate)";
    NODELET_ERROR("%s%s", fault_.c_str(), auto_recalibrate_ ? "; recalibrating when the view is clean floor" : "");
    publishPlaneLocked();
    if (auto_recalibrate_)
      startCollectingLocked();
  }

  Eigen::Vector3d gravityReferenceLocked() const
  {
    return gravity_up_cal_.isZero() ? current_.plane.normal : gravity_up_cal_;
  }

  void startCollectingLocked()
  {
    // A floor far from the calibration in use (saved or live) is refused, saying so: the camera was moved (start
    // with ignore_saved, or raise max_height_change), or what it sees is not the floor.
    CalibrationParams params = params_;
    if (calibrated_)
      params.expected_height_m = current_.height_m;
    calibrator_.reset(new FloorCalibrator(params));
    gravity_collector_.reset();
    state_ = State::kCollecting;
    ++attempt_;
  }

  void finishCollectingLocked(const ros::Time& stamp)
  {
    // Gravity from the IMU, when the robot stood still through the frames.
    const Eigen::Vector3d collected_up = gravity_collector_.up();
    if (!collected_up.isZero())
      calibrator_->setGravity(collected_up);
    gravity_note_ = gravity_collector_.note();
    CalibrationResult result = calibrator_->solve();
    result.stamp_s = stamp.toSec();
    state_ = State::kIdle;
    if (result.ok)
    {
      NODELET_INFO(
          "calibrated: %s%s", describe(result).c_str(),
          result.gravity_used
              ? (", gravity " + std::to_string(result.gravity_angle_rad * kRadToDeg) + " deg off the floor").c_str()
              : "");
      gravity_up_cal_ = collected_up;
      last_refusal_.clear();
      useLocked(result, "live");
      std::string error;
      if (save_calibration_ && !calibration_file_.empty() && !saveCalibrationYaml(calibration_file_, result, &error))
        NODELET_ERROR("calibration not saved to %s: %s", calibration_file_.c_str(), error.c_str());
    }
    else
    {
      last_refusal_ = result.reason;
      if (log_throttle_.pass("refused", 5.0))
        NODELET_ERROR("calibration refused (%s); %s", result.reason.c_str(),
                      calibrated_ ? "keeping the previous one" : "no calibration yet");
      // At start-up without any calibration, keep trying: the floor may come into view. So after a knock with
      // auto_recalibrate, until the view is clean floor again.
      if (((!calibrated_ && auto_calibrate_) || (!fault_.empty() && auto_recalibrate_)) && !service_waiting_)
        startCollectingLocked();
    }
    last_result_ = result;
    ++completed_;
    done_.notify_all();
  }

  bool onCalibrate(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    startCollectingLocked();
    service_waiting_ = true;
    const int completed_before = completed_;
    const int frames = frames_wanted_;
    const bool finished = done_.wait_for(lock, std::chrono::duration<double>(calibration_timeout_s_),
                                         [&] { return completed_ != completed_before || shutting_down_; });
    service_waiting_ = false;
    if (!finished || completed_ == completed_before)
    {
      state_ = State::kIdle;
      response.success = false;
      response.message = "no calibration: " + std::to_string(calibrator_->frames()) + " of " + std::to_string(frames) +
                         " frames arrived within " + std::to_string(calibration_timeout_s_) + " s" +
                         (last_input_error_.empty() ? std::string() : " (" + last_input_error_ + ")");
      return true;
    }
    response.success = last_result_.ok;
    response.message = last_result_.ok ? describe(last_result_) : "refused: " + last_result_.reason;
    return true;
  }

  void useLocked(const CalibrationResult& result, const std::string& source)
  {
    current_ = result;
    source_ = source;
    calibrated_ = true;
    transform_published_ = false;
    drift_ = DriftReport();
    fault_.clear();
    knock_.reset();
    if (source != "live")
      gravity_up_cal_.setZero();  // a loaded calibration carries no IMU reading: the floor's normal stands in
    if (!camera_frame_.empty())
      publishLocked();
  }

  // base_footprint -> camera frame, or -> the camera frame's parent when the tree already has one.
  void publishLocked()
  {
    geometry_msgs::TransformStamped transform;
    std::string why;
    const MountTransform made =
        mountTransform(*tf_buffer_, current_.baseFromCamera(offsets_), base_frame_, camera_frame_, camera_parent_frame_,
                       ros::WallTime::now() < parent_wait_until_, transform, &why);
    if (made == MountTransform::kWait)
      return;  // the next frame tries again (transform_published_ stays false)
    if (made == MountTransform::kError)
    {
      if (log_throttle_.pass("parent", 5.0))
        NODELET_ERROR("%s; not publishing", why.c_str());
      return;
    }
    transform.header.stamp = ros::Time::now();
    tf_broadcaster_.sendTransform(transform);
    publishPlaneLocked();
    transform_published_ = true;
  }

  void publishPlaneLocked()
  {
    plane_pub_.publish(floorPlaneMessage(current_, source_, gravity_up_cal_, fault_, camera_frame_, ros::Time::now()));
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    const ros::Time now = ros::Time::now();
    CalibrationSnapshot snapshot;
    snapshot.now_s = now.toSec();
    snapshot.imu = imu_.state(now);  // its own lock
    snapshot.imu_topic = imu_.topic();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      snapshot.calibrated = calibrated_;
      snapshot.collecting = state_ == State::kCollecting;
      snapshot.last_refusal = last_refusal_;
      snapshot.fault = fault_;
      snapshot.last_input_error = last_input_error_;
      snapshot.drift = drift_;
      snapshot.drift_warn_angle_rad = drift_warn_angle_rad_;
      snapshot.drift_warn_height_m = drift_warn_height_m_;
      snapshot.current = current_;
      snapshot.source = source_;
      snapshot.transform_published = transform_published_;
      snapshot.frames_rejected = frames_rejected_;
      snapshot.gravity_note = gravity_note_;
      snapshot.gravity_reference = gravityReferenceLocked();
    }
    diagnoseCalibration(snapshot, status);  // outside the lock: the frames need not wait for the text
  }

  // Parameters.
  std::string input_;
  std::string calibration_file_;
  bool auto_calibrate_ = true;
  std::string base_frame_;
  std::string camera_frame_;
  std::string camera_parent_frame_;
  MountOffsets offsets_;
  double drift_check_period_s_ = 5.0;
  double calibration_timeout_s_ = 15.0;
  bool auto_recalibrate_ = false;
  bool save_calibration_ = true;

  // State, all under mutex_.
  std::mutex mutex_;
  std::condition_variable done_;
  CalibrationParams params_;
  int frames_wanted_ = 10;
  double drift_warn_angle_rad_ = 0.035;
  double drift_warn_height_m_ = 0.02;
  State state_ = State::kIdle;
  std::unique_ptr<FloorCalibrator> calibrator_;
  bool calibrated_ = false;
  bool transform_published_ = false;
  bool service_waiting_ = false;
  bool shutting_down_ = false;
  int attempt_ = 0;
  int completed_ = 0;
  CalibrationResult current_;
  CalibrationResult last_result_;
  std::string source_;
  std::string last_refusal_;
  std::string last_input_error_;
  unsigned long frames_rejected_ = 0;
  DriftReport drift_;
  ros::Time last_drift_check_;
  // Gravity (issue 16).
  ImuInput imu_;                                              // its own lock
  GravityCollector gravity_collector_;                        // the calibration being collected
  Eigen::Vector3d gravity_up_cal_ = Eigen::Vector3d::Zero();  // "up" at the calibration in use (zero: none)
  std::string gravity_note_;
  std::string fault_;  // a knocked camera; cleared by a new calibration
  KnockDetector knock_;
  ros::WallTime parent_wait_until_;
  LatestIntrinsics intrinsics_;  // its own lock
  LogThrottle log_throttle_;     // its own lock
  StartupWait camera_info_wait_;
  OrganizedCloud cloud_;  // reused; the depth callback is not concurrent with itself

  // ROS.
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
  ros::Publisher plane_pub_;
  ros::CallbackQueue service_queue_;
  std::unique_ptr<ros::AsyncSpinner> service_spinner_;
  ros::ServiceServer calibrate_service_;
  ros::Subscriber depth_sub_;
  ros::Subscriber info_sub_;
  ros::Subscriber cloud_sub_;
  ros::Timer diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<CalibrationConfig>> reconfigure_;
};

}  // namespace floor_features

PLUGINLIB_EXPORT_CLASS(floor_features::FloorCalibrationNodelet, nodelet::Nodelet)
