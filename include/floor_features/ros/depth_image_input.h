// The nodelets' depth image subscription, through image_transport.
#pragma once

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <boost/function.hpp>
#include <memory>
#include <string>
#include <vector>

namespace floor_features
{
/// The topic a transport's subscriber listens on: the base topic itself for raw, else `<base>/<transport>`.
std::string transportTopic(const std::string& base_topic, const std::string& transport);

/// `requested` when it is among the `loadable` transports (names as "raw", "compressedDepth"), else raw and, in
/// `error`, why, naming what is installed.
std::string chooseTransport(const std::string& requested, const std::vector<std::string>& loadable, std::string* error);

/// Depth images through image_transport with the transport ~image_transport names (raw by default), so a bag
/// recorded with compressedDepth replays where that plugin is installed. Raw is image_transport's pass-through:
/// in one manager the callback gets the publisher's own message, zero copy.
class DepthImageInput
{
public:
  using Callback = boost::function<void(const sensor_msgs::ImageConstPtr&)>;

  /// Subscribes `name` (resolved in `nh` first, so a launch file's remap of the base topic applies to every
  /// transport's topic) with `transport` (the nodelet's ~image_transport; `private_nh` holds the plugins' own
  /// parameters, as `~<transport>/...`). A transport that is not installed falls back to raw; `error` says so.
  void subscribe(ros::NodeHandle& nh, const ros::NodeHandle& private_nh, const std::string& name,
                 const std::string& transport, uint32_t queue_size, const Callback& callback, std::string* error);
  void shutdown();
  bool subscribed() const { return static_cast<bool>(subscriber_); }
  /// The topic as subscribed, with the transport's suffix ("" before subscribe()).
  const std::string& topic() const { return topic_; }
  int publishers() const { return subscriber_ ? static_cast<int>(subscriber_.getNumPublishers()) : 0; }

private:
  std::unique_ptr<image_transport::ImageTransport> transport_;
  image_transport::Subscriber subscriber_;
  std::string topic_;
};

}  // namespace floor_features
