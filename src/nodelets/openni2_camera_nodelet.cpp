// floor_features/openni2_camera: depth frames from an OpenNI2 device (or an .oni recording) as
// depth/image_raw (16UC1, mm) and depth/camera_info. onInit never blocks: without a device it reports a
// throttled error and retries on a timer; the stream runs only while someone subscribes.
#include "floor_features/openni2/depth_device.h"
#include "floor_features/ros/conversions.h"
#include "floor_features/ros/diagnostics_timer.h"
#include "floor_features/ros/log_throttle.h"

#include <camera_info_manager/camera_info_manager.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

namespace floor_features
{
class Openni2CameraNodelet : public nodelet::Nodelet
{
public:
  ~Openni2CameraNodelet() override
  {
    retry_timer_.stop();
    diagnostics_timer_.stop();
    std::lock_guard<std::mutex> lock(device_mutex_);
    device_.close();  // waits for a frame callback in flight
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.param<std::string>("device_id", device_id_, "");
    pnh.param<std::string>("depth_frame_id", frame_id_, "camera_depth_optical_frame");
    pnh.param<std::string>("camera_name", camera_name_, "depth");
    pnh.param<std::string>("camera_info_url", camera_info_url_, "");
    std::string mode_text;
    pnh.param<std::string>("depth_mode", mode_text, "640x480@30");
    pnh.param("retry_period", retry_period_s_, 1.0);
    std::string error;
    if (!openni2::DepthMode::parse(mode_text, mode_, &error))
    {
      NODELET_ERROR("~depth_mode: %s; using %s", error.c_str(), openni2::DepthMode().toString().c_str());
      mode_ = openni2::DepthMode();
    }
    if (!(retry_period_s_ >= 0.1 && retry_period_s_ <= 60.0))
    {
      NODELET_ERROR("~retry_period %.3f s is outside 0.1..60 s; using 1 s", retry_period_s_);
      retry_period_s_ = 1.0;
    }

    ros::NodeHandle depth_nh(nh, "depth");
    if (!camera_info_url_.empty())
    {
      info_manager_ =
          std::make_shared<camera_info_manager::CameraInfoManager>(depth_nh, camera_name_, camera_info_url_);
      if (!info_manager_->isCalibrated())
        NODELET_WARN("camera_info_url '%s' gave no calibration; using the device's field of view",
                     camera_info_url_.c_str());
    }

    diagnostics_.reset(new diagnostic_updater::Updater(nh, pnh, getName()));
    diagnostics_->setHardwareID(device_id_.empty() ? "first OpenNI2 device" : device_id_);
    diagnostics_->add("camera", this, &Openni2CameraNodelet::diagnose);

    // Advertise before anything can connect; the callbacks start and stop the stream.
    std::lock_guard<std::mutex> lock(device_mutex_);
    ros::SubscriberStatusCallback connection = boost::bind(&Openni2CameraNodelet::updateStreaming, this);
    image_pub_ = depth_nh.advertise<sensor_msgs::Image>("image_raw", 2, connection, connection);
    info_pub_ = depth_nh.advertise<sensor_msgs::CameraInfo>("camera_info", 2, connection, connection);
    retry_timer_ =
        nh.createTimer(ros::Duration(retry_period_s_), boost::bind(&Openni2CameraNodelet::retry, this), false);
    diagnostics_timer_ = diagnosticsTimer(nh, *diagnostics_);
  }

  // Opens the device when it is not open (or was unplugged), then matches the stream to the subscribers.
  void retry()
  {
    std::lock_guard<std::mutex> lock(device_mutex_);
    if (device_.isOpen() && device_.disconnected())
    {
      NODELET_WARN("OpenNI2 device %s was unplugged; reopening", device_.description().c_str());
      device_.close();
    }
    if (!device_.isOpen())
    {
      std::string error;
      if (!device_.open(device_id_, &error))
      {
        last_error_ = error;
        if (log_throttle_.pass("open", 10.0))
          NODELET_ERROR("OpenNI2: %s; retrying every %.1f s", error.c_str(), retry_period_s_);
        return;
      }
      NODELET_INFO("OpenNI2: opened %s", device_.description().c_str());
      last_error_.clear();
    }
    updateStreamingLocked();
  }

  void updateStreaming()
  {
    std::lock_guard<std::mutex> lock(device_mutex_);
    updateStreamingLocked();
  }

  void updateStreamingLocked()
  {
    const bool wanted = image_pub_.getNumSubscribers() > 0 || info_pub_.getNumSubscribers() > 0;
    if (!device_.isOpen() || wanted == device_.isStreaming())
      return;
    if (!wanted)
    {
      device_.stop();
      NODELET_INFO("OpenNI2: no subscribers, depth stream stopped");
      return;
    }
    std::string error;
    if (!device_.start(
            mode_, [this](const openni2::DepthFrame& frame) { publish(frame); }, &error))
    {
      last_error_ = error;
      if (log_throttle_.pass("stream", 10.0))
        NODELET_ERROR("OpenNI2: %s", error.c_str());
      return;
    }
    NODELET_INFO("OpenNI2: depth stream %s started", mode_.toString().c_str());
  }

  // On the SDK's thread.
  void publish(const openni2::DepthFrame& frame)
  {
    const ros::Time stamp = ros::Time::now();
    sensor_msgs::ImagePtr image =
        depthImageFromBuffer(frame.data, frame.width, frame.height, frame.stride_bytes, stamp, frame_id_);
    sensor_msgs::CameraInfoPtr info;
    if (info_manager_ && info_manager_->isCalibrated())
    {
      info.reset(new sensor_msgs::CameraInfo(info_manager_->getCameraInfo()));
      info->header = image->header;
    }
    else
    {
      if (!frame.fov_reported && !fov_warned_.exchange(true))
        NODELET_WARN(
            "OpenNI2: the device reports no field of view; camera_info uses the nominal 58 x 45 deg "
            "(set ~camera_info_url for a calibration)");
      info = cameraInfoFromFieldOfView(frame.width, frame.height, frame.horizontal_fov_rad, frame.vertical_fov_rad,
                                       stamp, frame_id_);
    }
    image_pub_.publish(image);
    info_pub_.publish(info);
    ++frames_published_;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(device_mutex_);
    const unsigned long frames = frames_published_.load();
    const bool open = device_.isOpen();
    if (!open)
      status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no device: " + last_error_);
    else if (!last_error_.empty())
      status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, last_error_);
    else
      status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                     device_.isStreaming() ? "streaming" : "idle (no subscribers)");
    status.add("device", open ? device_.description() : std::string("none"));
    status.add("depth mode", mode_.toString());
    status.add("frames published", frames);
    status.add("rate [Hz]", static_cast<double>(frames - frames_at_last_diagnosis_));
    frames_at_last_diagnosis_ = frames;
  }

  std::string device_id_;
  std::string frame_id_;
  std::string camera_name_;
  std::string camera_info_url_;
  openni2::DepthMode mode_;
  double retry_period_s_ = 1.0;

  std::mutex device_mutex_;  // device_ open/close/start/stop, from timers and connection callbacks
  openni2::DepthDevice device_;
  std::string last_error_;
  LogThrottle log_throttle_;
  std::shared_ptr<camera_info_manager::CameraInfoManager> info_manager_;
  ros::Publisher image_pub_;
  ros::Publisher info_pub_;
  ros::Timer retry_timer_;
  ros::Timer diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  std::atomic<unsigned long> frames_published_ { 0 };
  std::atomic<bool> fov_warned_ { false };
  unsigned long frames_at_last_diagnosis_ = 0;
};

}  // namespace floor_features

PLUGINLIB_EXPORT_CLASS(floor_features::Openni2CameraNodelet, nodelet::Nodelet)
