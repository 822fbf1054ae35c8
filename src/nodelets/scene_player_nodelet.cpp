// floor_features/scene_player: the demo's and the tests' camera. Renders a simulator scene (test/scenes/*.yaml)
// into a loop of noisy depth frames once, in the background, then publishes depth/image_raw (16UC1, mm) and
// depth/camera_info at ~rate like a driver would: a new message per frame, shared, never touched after publish.
#include "floor_features/core/simulator.h"
#include "floor_features/ros/conversions.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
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
    ros::NodeHandle depth_nh(nh, "depth");
    image_pub_ = depth_nh.advertise<sensor_msgs::Image>("image_raw", 2);
    info_pub_ = depth_nh.advertise<sensor_msgs::CameraInfo>("camera_info", 2);

    diagnostics_.reset(new diagnostic_updater::Updater(nh, pnh, getName()));
    diagnostics_->setHardwareID("scene " + scene_.name);
    diagnostics_->add("scene player", this, &ScenePlayerNodelet::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_->update(); });

    // Rendering takes a while; onInit must not block the manager.
    renderer_ = std::thread([this] { render(); });
    timer_ = nh.createTimer(ros::Duration(1.0 / rate_hz_), &ScenePlayerNodelet::tick, this);
    NODELET_INFO("scene_player: '%s' (%s), %d frames at %.1f Hz", scene_.name.c_str(), scene_.description.c_str(),
                 frame_count_, rate_hz_);
  }

  void render()
  {
    SimulatedFrame frame;
    for (int i = 0; i < frame_count_ && !stop_; ++i)
    {
      renderFrame(scene_, frame, static_cast<std::uint64_t>(i));
      std::lock_guard<std::mutex> lock(frames_mutex_);
      frames_.push_back(frame.depth.data);
      intrinsics_ = frame.intrinsics;
    }
    rendered_ = true;
  }

  void tick(const ros::TimerEvent&)
  {
    if (!rendered_)
      return;
    const std::vector<std::uint16_t>& depth = frames_[next_ % frames_.size()];
    ++next_;
    const ros::Time stamp = ros::Time::now();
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
    ++published_;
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
  }

  Scene scene_;
  std::string frame_id_;
  double rate_hz_ = 30.0;
  int frame_count_ = 30;
  std::thread renderer_;
  std::atomic<bool> stop_ { false };
  std::atomic<bool> rendered_ { false };
  std::mutex frames_mutex_;
  std::vector<std::vector<std::uint16_t>> frames_;  // read-only once rendered_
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
