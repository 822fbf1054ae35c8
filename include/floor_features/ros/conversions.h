// ROS message <-> core conversions. Every input check a nodelet relies on lives here, so bad messages
// give a reason instead of a crash or a confident class.
#pragma once

#include "floor_features/common/types.h"

#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstdint>
#include <string>

namespace floor_features
{
/// A view of a depth image's buffer (no copy): 16UC1/mono16 (mm) or 32FC1 (m), little-endian, size and step
/// consistent with the data. False and why otherwise. The view is valid while `msg` lives.
bool depthViewFromImage(const sensor_msgs::Image& msg, DepthImageView& view, std::string* why);

/// Pinhole intrinsics from camera_info (K); the size must be set and K finite with positive focal lengths.
bool intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info, CameraIntrinsics& intrinsics, std::string* why);

/// An organized cloud from a PointCloud2 with float32 x, y, z fields (any other fields ignored).
bool cloudFromPointCloud2(const sensor_msgs::PointCloud2& msg, OrganizedCloud& cloud, std::string* why);

/// A 16UC1 depth image message from a buffer of millimetres (one copy: the driver's buffer is not ours).
sensor_msgs::ImagePtr depthImageFromBuffer(const std::uint16_t* data, int width, int height, std::size_t stride_bytes,
                                           const ros::Time& stamp, const std::string& frame_id);

/// camera_info of an ideal pinhole (no distortion) with these intrinsics.
sensor_msgs::CameraInfoPtr cameraInfoFromIntrinsics(const CameraIntrinsics& intrinsics, const ros::Time& stamp,
                                                    const std::string& frame_id);

/// Pinhole camera_info from the sensor's fields of view [rad], principal point at the image centre, no distortion.
sensor_msgs::CameraInfoPtr cameraInfoFromFieldOfView(int width, int height, double horizontal_fov_rad,
                                                     double vertical_fov_rad, const ros::Time& stamp,
                                                     const std::string& frame_id);

}  // namespace floor_features
