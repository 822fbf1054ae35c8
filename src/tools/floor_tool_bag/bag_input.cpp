// floor_tool's bag INPUT (README, Files, without ROS): the frames of a depth image topic (16UC1 mm or 32FC1 m, with
// the camera_info of its sibling topic) or of an organized PointCloud2 topic, through rosbag's C++ API and the
// conversions the nodelets use; with odometry, base_footprint in odom from the bag's /tf at each frame's stamp
// (tf2's interpolation, as the mapper looks it up). Linked into floor_tool in the catkin build only; the core-only
// floor_tool answers a .bag INPUT saying it was built without ROS.
#include "../floor_tool/tool_input.h"
#include "floor_features/ros/conversions.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace floor_features
{
namespace tool
{
namespace
{
const char* const kImageType = "sensor_msgs/Image";
const char* const kCloudType = "sensor_msgs/PointCloud2";
const char* const kInfoType = "sensor_msgs/CameraInfo";

bool fail(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
  return false;
}

std::string globalName(const std::string& topic)
{
  return topic.empty() || topic[0] == '/' ? topic : "/" + topic;
}

/// The camera_info topic beside an image topic: its last path element replaced (/camera/depth/camera_info).
std::string siblingInfoTopic(const std::string& image_topic)
{
  const std::size_t slash = image_topic.find_last_of('/');
  return (slash == std::string::npos ? std::string() : image_topic.substr(0, slash + 1)) + "camera_info";
}

std::string topicList(const std::map<std::string, std::string>& types)
{
  std::string out;
  for (const auto& entry : types)
    out += (out.empty() ? "" : ", ") + entry.first + " (" + entry.second + ")";
  return out.empty() ? "none" : out;
}

bool isDepthEncoding(const std::string& encoding)
{
  namespace enc = sensor_msgs::image_encodings;
  return encoding == enc::TYPE_16UC1 || encoding == enc::MONO16 || encoding == enc::TYPE_32FC1;
}

/// The bag's one Image topic whose first message is a depth image; false and the candidates otherwise.
bool defaultDepthTopic(const rosbag::Bag& bag, const std::string& path, const std::map<std::string, std::string>& types,
                       const std::map<std::string, std::string>& stored_names, std::string& topic, std::string* error)
{
  std::vector<std::string> depth, other_images, clouds;
  for (const auto& entry : types)
  {
    if (entry.second == kCloudType)
      clouds.push_back(entry.first);
    if (entry.second != kImageType)
      continue;
    rosbag::View view(bag, rosbag::TopicQuery(stored_names.at(entry.first)));
    const sensor_msgs::Image::ConstPtr first =
        view.begin() == view.end() ? nullptr : view.begin()->instantiate<sensor_msgs::Image>();
    if (first && isDepthEncoding(first->encoding))
      depth.push_back(entry.first);
    else
      other_images.push_back(entry.first + (first ? " (" + first->encoding + ")" : std::string(" (empty)")));
  }
  if (depth.size() == 1)
  {
    topic = depth[0];
    return true;
  }
  const auto join = [](const std::vector<std::string>& names)
  {
    std::string out;
    for (const std::string& name : names)
      out += (out.empty() ? "" : ", ") + name;
    return out.empty() ? std::string("none") : out;
  };
  if (depth.empty())
    return fail(error, path + " has no depth image topic (sensor_msgs/Image 16UC1 or 32FC1): images " +
                           join(other_images) + ", organized-cloud candidates " + join(clouds) +
                           "; pick one with --topic");
  return fail(error, path + " has " + std::to_string(depth.size()) + " depth image topics (" + join(depth) +
                         "): pick one with --topic");
}

/// Yaw of a planar rotation [rad].
double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

/// The bag's /tf and /tf_static, all of it kept (the cache spans the whole bag).
bool loadTf(const rosbag::Bag& bag, tf2::BufferCore*& buffer_out, std::unique_ptr<tf2::BufferCore>& owner)
{
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string> { "/tf", "/tf_static", "tf", "tf_static" }));
  const double span_s = view.size() ? (view.getEndTime() - view.getBeginTime()).toSec() : 0.0;
  owner.reset(new tf2::BufferCore(ros::Duration(span_s + 10.0)));
  for (const rosbag::MessageInstance& m : view)
  {
    const tf2_msgs::TFMessage::ConstPtr tf = m.instantiate<tf2_msgs::TFMessage>();
    if (!tf)
      continue;
    const bool is_static = globalName(m.getTopic()) == "/tf_static";
    for (const geometry_msgs::TransformStamped& t : tf->transforms)
      owner->setTransform(t, "bag", is_static);
  }
  buffer_out = owner.get();
  return view.size() > 0;
}

bool readBag(const std::string& path, const BagQuery& query, const BagFrameUse& use, std::string* error)
{
  try
  {
    rosbag::Bag bag;
    try
    {
      bag.open(path, rosbag::bagmode::Read);
    }
    catch (const rosbag::BagException& e)
    {
      return fail(error, "cannot read bag '" + path + "': " + e.what());
    }
    // Topics by their global names: a bag written with relative names (floor_sim bag without --prefix) is played
    // from the root namespace, so "depth/image_raw" is /depth/image_raw.
    std::map<std::string, std::string> types;         // topic -> datatype
    std::map<std::string, std::string> stored_names;  // topic -> its name in the bag
    {
      rosbag::View all(bag);
      for (const rosbag::ConnectionInfo* connection : all.getConnections())
      {
        types[globalName(connection->topic)] = connection->datatype;
        stored_names[globalName(connection->topic)] = connection->topic;
      }
    }
    std::string topic = globalName(query.topic);
    if (topic.empty() && !defaultDepthTopic(bag, path, types, stored_names, topic, error))
      return false;
    const auto type = types.find(topic);
    if (type == types.end())
      return fail(error, path + " has no topic '" + topic + "' (its topics: " + topicList(types) + ")");
    const bool is_image = type->second == kImageType;
    if (!is_image && type->second != kCloudType)
      return fail(error, "'" + topic + "' in " + path + " is a " + type->second + ", not a " + kImageType +
                             " depth image or a " + kCloudType);

    const std::string info_topic = siblingInfoTopic(topic);
    sensor_msgs::CameraInfo::ConstPtr info;  // the latest before the image, else the bag's first
    if (is_image)
    {
      const auto info_type = types.find(info_topic);
      if (info_type == types.end() || info_type->second != kInfoType)
        return fail(error, "no camera_info for '" + topic + "': " + path + " has no " + kInfoType + " topic '" +
                               info_topic + "' beside it");
      rosbag::View infos(bag, rosbag::TopicQuery(stored_names.at(info_topic)));
      if (infos.begin() != infos.end())
        info = infos.begin()->instantiate<sensor_msgs::CameraInfo>();
      if (!info)
        return fail(error, "no camera_info for '" + topic + "': '" + info_topic + "' in " + path + " is empty");
    }

    rosbag::View frames_view(bag, rosbag::TopicQuery(stored_names.at(topic)));
    const int frames = static_cast<int>(frames_view.size());
    if (query.first_frame >= frames)
      return fail(error, "frame " + std::to_string(query.first_frame) + " is out of range: '" + topic + "' in " + path +
                             " has " + std::to_string(frames) + " frames" +
                             (frames > 0 ? " (0.." + std::to_string(frames - 1) + ")" : std::string()));

    std::unique_ptr<tf2::BufferCore> tf_owner;
    tf2::BufferCore* tf = nullptr;
    if (query.with_odometry && !loadTf(bag, tf, tf_owner))
      return fail(error, path + " has no /tf: fuse needs " + query.odom_frame + " -> " + query.base_frame +
                             " at each frame's stamp");

    const int end = query.frame_count < 0 ? frames : std::min(frames, query.first_frame + query.frame_count);
    std::vector<std::string> topics { stored_names.at(topic) };
    if (is_image)
      topics.push_back(stored_names.at(info_topic));
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    int index = -1;
    for (const rosbag::MessageInstance& m : view)
    {
      if (is_image && globalName(m.getTopic()) == info_topic)
      {
        const sensor_msgs::CameraInfo::ConstPtr latest = m.instantiate<sensor_msgs::CameraInfo>();
        if (latest)
          info = latest;
        continue;
      }
      ++index;
      if (index < query.first_frame)
        continue;
      if (index >= end)
        break;
      BagFrame frame;
      frame.index = index;
      frame.topic = topic;
      frame.input.path = path + ":" + topic + "#" + std::to_string(index);
      const std::string where = "'" + topic + "' frame " + std::to_string(index) + " in " + path + ": ";
      ros::Time stamp;
      if (is_image)
      {
        const sensor_msgs::Image::ConstPtr image = m.instantiate<sensor_msgs::Image>();
        if (!image)
          return fail(error, where + "not a " + std::string(kImageType));
        std::string why;
        DepthImageView view_of_image;
        if (!depthViewFromImage(*image, view_of_image, &why))
          return fail(error, where + why);
        if (!intrinsicsFromCameraInfo(*info, frame.input.intrinsics, &why))
          return fail(error, where + why + " (from '" + info_topic + "')");
        if (frame.input.intrinsics.width != view_of_image.width ||
            frame.input.intrinsics.height != view_of_image.height)
          return fail(error, where + "the image is " + std::to_string(view_of_image.width) + "x" +
                                 std::to_string(view_of_image.height) + " px, its camera_info ('" + info_topic + "') " +
                                 std::to_string(frame.input.intrinsics.width) + "x" +
                                 std::to_string(frame.input.intrinsics.height));
        // std::shared_ptr that keeps roscpp's boost::shared_ptr: it owns the pixels the view shows.
        frame.input.message = std::shared_ptr<const void>(image.get(), [image](const void*) {});
        frame.input.message_view = view_of_image;
        frame.input.from_depth_image = true;
        depthToCloud(view_of_image, frame.input.intrinsics, frame.input.cloud);
        stamp = image->header.stamp;
      }
      else
      {
        const sensor_msgs::PointCloud2::ConstPtr cloud = m.instantiate<sensor_msgs::PointCloud2>();
        if (!cloud)
          return fail(error, where + "not a " + std::string(kCloudType));
        std::string why;
        if (!cloudFromPointCloud2(*cloud, frame.input.cloud, &why))
          return fail(error, where + why);
        if (!frame.input.cloud.isOrganized())
          return fail(error, where + "the cloud is not organized (" + std::to_string(cloud->width) + " x " +
                                 std::to_string(cloud->height) +
                                 " points): the calibration and the classifier "
                                 "need the image's rows");
        stamp = cloud->header.stamp;
      }
      if (stamp.isZero())
        stamp = m.getTime();
      frame.stamp_s = stamp.toSec();
      if (tf)
      {
        try
        {
          const geometry_msgs::TransformStamped t = tf->lookupTransform(query.odom_frame, query.base_frame, stamp);
          frame.pose.x_m = t.transform.translation.x;
          frame.pose.y_m = t.transform.translation.y;
          frame.pose.yaw_rad = yawOf(t.transform.rotation);
          frame.has_pose = true;
        }
        catch (const tf2::TransformException& e)
        {
          frame.pose_error = e.what();
        }
      }
      if (!use(frame))
        break;
    }
    return true;
  }
  catch (const std::exception& e)  // rosbag's exceptions on a damaged bag
  {
    return fail(error, "cannot read bag '" + path + "': " + e.what());
  }
}

const bool registered = registerBagReader(&readBag);

}  // namespace
}  // namespace tool
}  // namespace floor_features
