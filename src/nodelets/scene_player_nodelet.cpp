// floor_features/scene_player: the demo's and the tests' camera. Renders a simulator scene (src/sim/scenes/*.yaml)
// into a loop of noisy depth frames once, in the background, then publishes depth/image_raw (16UC1, mm) and
// depth/camera_info at ~rate like a driver would: a new message per frame, shared, never touched after publish.
// A scene that moves (a trajectory or moving objects) is played as a drive: frame i shows the scene at
// t = i / rate, and tf odom -> base_footprint carries the odometry at the image's stamp (exact, or with the
// scene's or the ~odometry_* parameters' drift and noise). odom is the world frame at the start pose, so each
// loop of the drive starts again at (0, 0, 0): a jump back, as a looping bag (~loop: false holds the last frame
// and pose instead). A static scene publishes no tf, as before; base_footprint -> camera is the calibration's.
// With ~imu, the scene's accelerometer on `imu` at ~imu_rate: a camera-mounted one in the optical frame,
// a robot-mounted one in base_footprint (the robot's tilt; the simulator's knock is the camera's alone).
#include "floor_features/common/plane.h"
#include "floor_features/ros/conversions.h"
#include "floor_features/ros/diagnostics_timer.h"
#include "floor_features/sim/simulator.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/TransformStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/transform_broadcaster.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace floor_features
{
class ScenePlayerNodelet : public nodelet::Nodelet
{
public:
  ~ScenePlayerNodelet() override
  {
    stop_ = true;
    timer_.stop();
    imu_timer_.stop();
    if (renderer_.joinable())
      renderer_.join();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string scene_path;
    pnh.param<std::string>("scene", scene_path, "");
    pnh.param<std::string>("depth_frame_id", frame_id_, "camera_depth_optical_frame");
    pnh.param("rate", rate_hz_, 30.0);
    pnh.param("frames", frame_count_, 30);
    // As rosbag play's --delay: a pipeline loaded alongside (a calibration from its file, its tf) is up before the
    // first frame, so that frame is not refused.
    double start_delay_s = 0.0;
    pnh.param("start_delay", start_delay_s, 0.0);
    if (!(start_delay_s >= 0.0 && start_delay_s <= 3600.0))
    {
      NODELET_ERROR("~start_delay %.3f s is outside 0..3600 s; starting at once", start_delay_s);
      start_delay_s = 0.0;
    }
    start_after_ = ros::Time::now() + ros::Duration(start_delay_s);
    if (!(rate_hz_ > 0.0 && rate_hz_ <= 1000.0))
    {
      NODELET_ERROR("~rate %.3f Hz is outside 0..1000 Hz; using 30 Hz", rate_hz_);
      rate_hz_ = 30.0;
    }
    if (frame_count_ < 1 || frame_count_ > 600)
    {
      NODELET_ERROR("~frames %d is outside 1..600; using 30", frame_count_);
      frame_count_ = 30;
    }
    std::string error;
    if (!loadSceneFile(scene_path, scene_, &error))
    {
      NODELET_ERROR("scene_player: cannot load scene '%s': %s", scene_path.c_str(), error.c_str());
      return;
    }
    if (scene_.moves())
      setUpDrive(pnh);
    // A robot standing still has odometry too: with ~still_odometry a still scene publishes odom -> base_footprint
    // (identity) at each image stamp, for the floor mapper (the demo).
    pnh.param("still_odometry", still_odometry_, false);
    if (!drive_ && still_odometry_)
    {
      pnh.param<std::string>("odom_frame", odom_frame_, "odom");
      pnh.param<std::string>("base_frame", base_frame_, "base_footprint");
      tf_broadcaster_.reset(new tf2_ros::TransformBroadcaster());
    }
    bool publish_imu = false;
    pnh.param("imu", publish_imu, false);
    double imu_rate_hz = 100.0;
    pnh.param("imu_rate", imu_rate_hz, imu_rate_hz);
    if (publish_imu)
    {
      if (!(imu_rate_hz > 0.0 && imu_rate_hz <= 1000.0))
      {
        NODELET_ERROR("~imu_rate %.3f Hz is outside 0..1000 Hz; using 100 Hz", imu_rate_hz);
        imu_rate_hz = 100.0;
      }
      pnh.param<std::string>("base_frame", base_frame_, base_frame_);
      imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu", 20);
      imu_timer_ = nh.createTimer(ros::Duration(1.0 / imu_rate_hz), &ScenePlayerNodelet::tickImu, this);
    }
    ros::NodeHandle depth_nh(nh, "depth");
    image_pub_ = depth_nh.advertise<sensor_msgs::Image>("image_raw", 2);
    info_pub_ = depth_nh.advertise<sensor_msgs::CameraInfo>("camera_info", 2);

    diagnostics_.reset(new diagnostic_updater::Updater(nh, pnh, getName()));
    diagnostics_->setHardwareID("scene " + scene_.name);
    diagnostics_->add("scene player", this, &ScenePlayerNodelet::diagnose);
    diagnostics_timer_ = diagnosticsTimer(nh, *diagnostics_);

    // Rendering takes a while; onInit must not block the manager.
    renderer_ = std::thread([this] { render(); });
    timer_ = nh.createTimer(ros::Duration(1.0 / rate_hz_), &ScenePlayerNodelet::tick, this);
    NODELET_INFO("scene_player: '%s' (%s), %d frames at %.1f Hz%s", scene_.name.c_str(), scene_.description.c_str(),
                 frame_count_, rate_hz_,
                 drive_ ? (", a drive with tf " + odom_frame_ + " -> " + base_frame_).c_str() : "");
  }

  /// A scene that moves: its frame count from the trajectory, the tf frames, the odometry's errors.
  void setUpDrive(ros::NodeHandle& pnh)
  {
    drive_ = true;
    pnh.param<std::string>("odom_frame", odom_frame_, "odom");
    pnh.param<std::string>("base_frame", base_frame_, "base_footprint");
    pnh.param("loop", loop_, true);
    // The scene's odometry block is the default; the parameters override it field by field.
    OdometryModel odometry = scene_.odometry;
    pnh.param("odometry_drift_per_m", odometry.drift_per_m, odometry.drift_per_m);
    pnh.param("odometry_yaw_drift_per_rad", odometry.yaw_drift_per_rad, odometry.yaw_drift_per_rad);
    pnh.param("odometry_yaw_drift_rad_per_m", odometry.yaw_drift_rad_per_m, odometry.yaw_drift_rad_per_m);
    pnh.param("odometry_noise_m", odometry.noise_m, odometry.noise_m);
    pnh.param("odometry_yaw_noise_rad", odometry.yaw_noise_rad, odometry.yaw_noise_rad);
    int seed = static_cast<int>(scene_.odometry.seed);
    pnh.param("odometry_seed", seed, seed);
    odometry.seed = static_cast<std::uint64_t>(seed);
    const std::string why = odometry.validate();
    if (why.empty())
      scene_.odometry = odometry;
    else
      NODELET_ERROR("scene_player: ~odometry_*: %s; using the scene's odometry", why.c_str());
    // A trajectory sets the length; moving objects alone play for ~frames.
    const double duration_s = trajectoryDuration(scene_);
    if (duration_s > 0.0)
    {
      DriveRecordingOptions recording;
      recording.rate_hz = rate_hz_;
      const int frames = recording.frameCount(scene_);
      frame_count_ = std::min(frames, kMaxDriveFrames);
      if (frames > kMaxDriveFrames)
        NODELET_ERROR("scene_player: the drive has %d frames at %.1f Hz; playing its first %d", frames, rate_hz_,
                      kMaxDriveFrames);
    }
    tf_broadcaster_.reset(new tf2_ros::TransformBroadcaster());
  }

  void render()
  {
    SimulatedFrame frame;
    Scene at;
    for (int i = 0; i < frame_count_ && !stop_; ++i)
    {
      PlanarPose odometry;
      if (drive_)
      {
        const double t_s = i / rate_hz_;
        std::string error;
        if (!sceneAt(scene_, t_s, at, &error))
        {
          // The loader checks the whole trajectory, so this cannot happen with a loaded scene.
          NODELET_ERROR("scene_player: %s at t = %.3f s; the drive ends there", error.c_str(), t_s);
          break;
        }
        renderFrame(at, frame, static_cast<std::uint64_t>(i));
        odometry = reportedOdometry(scene_, t_s);
      }
      else
        renderFrame(scene_, frame, static_cast<std::uint64_t>(i));
      const Eigen::Vector3d imu_up = imuReading(drive_ ? at : scene_, static_cast<std::uint64_t>(i));
      std::lock_guard<std::mutex> lock(frames_mutex_);
      frames_.push_back(frame.depth.data);
      imu_ups_.push_back(imu_up);
      poses_.push_back(odometry);
      intrinsics_ = frame.intrinsics;
    }
    rendered_ = !frames_.empty();
  }

  void tick(const ros::TimerEvent&)
  {
    if (!rendered_ || ros::Time::now() < start_after_)
      return;
    // A drive that does not loop holds its last frame and pose.
    const std::size_t index = (drive_ && !loop_) ? std::min(next_, frames_.size() - 1) : next_ % frames_.size();
    const std::vector<std::uint16_t>& depth = frames_[index];
    ++next_;
    const ros::Time stamp = ros::Time::now();
    if (drive_)
      publishOdometry(poses_[index], stamp);
    else if (still_odometry_)
      publishOdometry(PlanarPose(), stamp);
    sensor_msgs::ImagePtr image =
        depthImageFromBuffer(depth.data(), intrinsics_.width, intrinsics_.height,
                             static_cast<std::size_t>(intrinsics_.width) * 2u, stamp, frame_id_);
    image->header.seq = static_cast<std::uint32_t>(next_);  // a driver numbers its frames: gaps are drops
    sensor_msgs::CameraInfoPtr info = cameraInfoFromIntrinsics(intrinsics_, stamp, frame_id_);
    info->header.seq = image->header.seq;
    // camera_info first: a subscriber that pairs them by arrival has the intrinsics when the image comes.
    info_pub_.publish(info);
    image_pub_.publish(image);
    // Hold the last frame so its address cannot be reused while the diagnostics name it.
    std::lock_guard<std::mutex> lock(frames_mutex_);
    last_published_ = image;
    last_pose_ = poses_[index];
    last_index_ = index;
    ++published_;
  }

  /// "Up" as the scene's IMU reads it at frame i, in the frame it is published in: the optical frame for the
  /// camera's own, base_footprint for the robot's (the simulator gives it through the mount as measured, i.e. the
  /// camera's pose less the knock: turned back with that same mount).
  static Eigen::Vector3d imuReading(const Scene& scene, std::uint64_t i)
  {
    const Eigen::Vector3d up_optical = imuUpOptical(scene, i).normalized();
    if (scene.imu.mount == ImuModel::Mount::kCamera)
      return up_optical;
    const Plane measured = planeFromPose(scene.camera.height_m, scene.camera.pitch_rad - scene.imu.knock_rad.x(),
                                         scene.camera.roll_rad - scene.imu.knock_rad.y());
    return baseFromCamera(measured).linear() * up_optical;
  }

  void tickImu(const ros::TimerEvent&)
  {
    if (!rendered_)
      return;
    Eigen::Vector3d up;
    {
      std::lock_guard<std::mutex> lock(frames_mutex_);
      up = imu_ups_[last_index_];
    }
    constexpr double kGravity = 9.80665;
    sensor_msgs::ImuPtr imu(new sensor_msgs::Imu);
    imu->header.stamp = ros::Time::now();
    imu->header.frame_id = scene_.imu.mount == ImuModel::Mount::kCamera ? frame_id_ : base_frame_;
    imu->orientation_covariance[0] = -1.0;  // an accelerometer and a gyro, no orientation
    imu->linear_acceleration.x = up.x() * kGravity;
    imu->linear_acceleration.y = up.y() * kGravity;
    imu->linear_acceleration.z = up.z() * kGravity;
    // A still scene's gyro reads zero; a drive's turning is not simulated: no rate reading.
    if (drive_)
      imu->angular_velocity_covariance[0] = -1.0;
    imu_pub_.publish(imu);
  }

  /// tf odom -> base_footprint at the image's stamp, sent before the image so a consumer finds it at once.
  void publishOdometry(const PlanarPose& pose, const ros::Time& stamp)
  {
    geometry_msgs::TransformStamped transform;
    transform.header.stamp = stamp;
    transform.header.frame_id = odom_frame_;
    transform.child_frame_id = base_frame_;
    transform.transform.translation.x = pose.x_m;
    transform.transform.translation.y = pose.y_m;
    transform.transform.translation.z = 0.0;
    transform.transform.rotation.z = std::sin(0.5 * pose.yaw_rad);
    transform.transform.rotation.w = std::cos(0.5 * pose.yaw_rad);
    tf_broadcaster_->sendTransform(transform);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    using diagnostic_msgs::DiagnosticStatus;
    if (!rendered_)
      status.summary(DiagnosticStatus::WARN, "rendering the scene");
    else
      status.summary(DiagnosticStatus::OK, "playing " + scene_.name);
    const unsigned long published = published_.load();
    status.add("frames published", published);
    status.add("rate [Hz]", static_cast<double>(published - published_at_last_diagnosis_));
    published_at_last_diagnosis_ = published;
    // In one manager, subscribers get this very object (zero copy); the classifier reports what it got.
    std::lock_guard<std::mutex> lock(frames_mutex_);
    status.add("last published address", std::to_string(reinterpret_cast<std::uintptr_t>(last_published_.get())));
    if (drive_)
    {
      status.add("drive [s]", trajectoryDuration(scene_));
      status.add("drive frames", frame_count_);
      status.add("odometry", scene_.odometry.exact() ? std::string("exact") : std::string("with drift/noise"));
      status.add("tf", odom_frame_ + " -> " + base_frame_);
      status.add("odometry x, y [m], yaw [rad]", std::to_string(last_pose_.x_m) + ", " +
                                                     std::to_string(last_pose_.y_m) + ", " +
                                                     std::to_string(last_pose_.yaw_rad));
    }
  }

  // 60 s at 30 Hz of VGA depth: ~1.1 GB, rendered once.
  static constexpr int kMaxDriveFrames = 1800;

  Scene scene_;
  std::string frame_id_;
  bool still_odometry_ = false;  // a still scene publishes identity odometry
  bool drive_ = false;           // the scene moves: frames along its trajectory, tf odom -> base_footprint
  bool loop_ = true;
  std::string odom_frame_ = "odom";
  std::string base_frame_ = "base_footprint";
  std::vector<PlanarPose> poses_;  // the reported odometry of each frame; read-only once rendered_
  PlanarPose last_pose_;           // under frames_mutex_
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
  double rate_hz_ = 30.0;
  int frame_count_ = 30;
  ros::Time start_after_;  // no frame before this (~start_delay after loading)
  std::thread renderer_;
  std::atomic<bool> stop_ { false };
  std::atomic<bool> rendered_ { false };
  std::mutex frames_mutex_;
  std::vector<std::vector<std::uint16_t>> frames_;  // read-only once rendered_
  std::vector<Eigen::Vector3d> imu_ups_;            // per frame (imuReading); read-only once rendered_
  std::size_t last_index_ = 0;                      // the frame published last, under frames_mutex_
  ros::Publisher imu_pub_;
  ros::Timer imu_timer_;
  CameraIntrinsics intrinsics_;
  std::size_t next_ = 0;
  std::atomic<unsigned long> published_ { 0 };
  unsigned long published_at_last_diagnosis_ = 0;
  sensor_msgs::ImageConstPtr last_published_;  // under frames_mutex_
  ros::Publisher image_pub_;
  ros::Publisher info_pub_;
  ros::Timer timer_;
  ros::Timer diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace floor_features

PLUGINLIB_EXPORT_CLASS(floor_features::ScenePlayerNodelet, nodelet::Nodelet)
