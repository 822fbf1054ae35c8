// libFuzzer target: a sensor_msgs/Image + camera_info as a driver (or an attacker on the bus) might send
// them -> depthViewFromImage + intrinsicsFromCameraInfo -> depthToCloud and the classifier, as the
// classifier nodelet does. Sizes, steps, encodings, endianness, intrinsics and pixels all come from the input.
#include "floor_features/classifier/classifier.h"
#include "floor_features/ros/conversions.h"
#include "fuzz_camera.h"

#include <fuzzer/FuzzedDataProvider.h>
#include <sensor_msgs/image_encodings.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace floor_features;
  namespace enc = sensor_msgs::image_encodings;
  FuzzedDataProvider in(data, size);
  static const char* const kEncodings[] = { enc::TYPE_16UC1.c_str(), enc::MONO16.c_str(),     enc::TYPE_32FC1.c_str(),
                                            enc::RGB8.c_str(),       enc::TYPE_8UC1.c_str(),  enc::TYPE_16SC1.c_str(),
                                            enc::TYPE_32FC3.c_str(), enc::TYPE_64FC1.c_str(), "" };
  sensor_msgs::Image image;
  image.encoding = in.ConsumeBool() ? std::string(in.PickValueInArray(kEncodings)) : in.ConsumeRandomLengthString(16);
  image.width = fuzz::consumeSize(in, 96);
  image.height = fuzz::consumeSize(in, 96);
  image.is_bigendian = in.ConsumeIntegral<std::uint8_t>() < 16 ? 1 : 0;
  const std::uint32_t bytes_per_pixel = image.encoding == enc::TYPE_32FC1 ? 4u : 2u;
  image.step = in.ConsumeBool() ? image.width * bytes_per_pixel + in.ConsumeIntegralInRange<std::uint32_t>(0, 8)
                                : in.ConsumeIntegral<std::uint32_t>();

  sensor_msgs::CameraInfo info;
  const bool same_size = in.ConsumeBool();
  info.width = same_size ? image.width : fuzz::consumeSize(in, 96);
  info.height = same_size ? image.height : fuzz::consumeSize(in, 96);
  if (in.ConsumeBool())
  {
    // A plausible pinhole for this size, perturbed.
    info.K = { 0.9 * image.width + in.ConsumeFloatingPointInRange<double>(-10.0, 10.0),
               0.0,
               0.5 * image.width,
               0.0,
               0.9 * image.width + in.ConsumeFloatingPointInRange<double>(-10.0, 10.0),
               0.5 * image.height,
               0.0,
               0.0,
               1.0 };
  }
  else
  {
    for (double& k : info.K)
      k = in.ConsumeFloatingPoint<double>();  // NaN, Inf, zeros, negatives
  }
  image.data = fuzz::claimedData(in.ConsumeRemainingBytes<std::uint8_t>(),
                                 static_cast<std::size_t>(image.step) * image.height, 2);

  DepthImageView view;
  CameraIntrinsics intrinsics;
  std::string why;
  if (!depthViewFromImage(image, view, &why))
  {
    if (why.empty())
      __builtin_trap();
    return 0;
  }
  // The view never reaches beyond the message's buffer.
  if (view.data != image.data.data() || view.step_bytes * static_cast<std::size_t>(view.height) > image.data.size())
    __builtin_trap();
  if (!intrinsicsFromCameraInfo(info, intrinsics, &why))
  {
    if (why.empty())
      __builtin_trap();
    return 0;
  }
  if (intrinsics.width != view.width || intrinsics.height != view.height)
    return 0;  // the nodelet refuses this pair

  OrganizedCloud cloud;
  depthToCloud(view, intrinsics, cloud);
  if (cloud.points.size() != static_cast<std::size_t>(view.width) * static_cast<std::size_t>(view.height))
    __builtin_trap();
  bool any_valid = false;
  for (const Eigen::Vector3f& p : cloud.points)
    any_valid = any_valid || p.allFinite();

  static FloorClassifier classifier(fuzz::fuzzParams());
  const Eigen::Isometry3d base_from_camera = fuzz::fuzzBaseFromCamera();
  fuzz::checkGrid(classifier.classify(view, intrinsics, base_from_camera), any_valid);
  if (cloud.isOrganized())
    fuzz::checkGrid(classifier.classify(cloud, base_from_camera), any_valid);
  return 0;
}
