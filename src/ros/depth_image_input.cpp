// Depth images through image_transport: see depth_image_input.h.
#include "floor_features/ros/depth_image_input.h"

#include <algorithm>

namespace floor_features
{
std::string transportTopic(const std::string& base_topic, const std::string& transport)
{
  return transport == "raw" ? base_topic : base_topic + "/" + transport;
}

std::string chooseTransport(const std::string& requested, const std::vector<std::string>& loadable, std::string* error)
{
  if (std::find(loadable.begin(), loadable.end(), requested) != loadable.end())
    return requested;
  if (error)
  {
    std::string installed;
    for (const std::string& name : loadable)
      installed += (installed.empty() ? "" : ", ") + name;
    *error = "~image_transport '" + requested +
             "' is not installed (installed: " + (installed.empty() ? std::string("none") : installed) + "); using raw";
  }
  return "raw";
}

void DepthImageInput::subscribe(ros::NodeHandle& nh, const ros::NodeHandle& private_nh, const std::string& name,
                                const std::string& transport, uint32_t queue_size, const Callback& callback,
                                std::string* error)
{
  if (!transport_)
    transport_.reset(new image_transport::ImageTransport(nh));
  // getLoadableTransports() names them by plugin class, "image_transport/raw".
  std::vector<std::string> loadable;
  for (const std::string& plugin : transport_->getLoadableTransports())
    loadable.push_back(plugin.substr(plugin.rfind('/') + 1));
  if (error)
    error->clear();
  const std::string chosen = chooseTransport(transport, loadable, error);
  // image_transport appends the transport's suffix to the name it is given without resolving it, so a remap of
  // the base topic would apply to raw alone: resolve first (as image_view does).
  const std::string base_topic = nh.resolveName(name);
  // TransportHints would read the transport again from a parameter (default: its first argument); the nodelet has
  // read ~image_transport already and may have refused it, so the hints look under a name nobody sets.
  const image_transport::TransportHints hints(chosen, ros::TransportHints(), private_nh, "image_transport_checked");
  subscriber_ = transport_->subscribe(base_topic, queue_size, callback, ros::VoidPtr(), hints);
  topic_ = transportTopic(base_topic, chosen);
}

void DepthImageInput::shutdown()
{
  subscriber_.shutdown();
  subscriber_ = image_transport::Subscriber();
}

}  // namespace floor_features
