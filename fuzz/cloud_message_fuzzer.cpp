// libFuzzer target: a sensor_msgs/PointCloud2 with fuzzed fields, offsets, steps, sizes and data ->
// cloudFromPointCloud2 -> the classifier, as the classifier nodelet does with ~input cloud.
#include "floor_features/classifier/classifier.h"
#include "floor_features/ros/conversions.h"
#include "fuzz_camera.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace floor_features;
  FuzzedDataProvider in(data, size);
  static const char* const kNames[] = { "x", "y", "z", "rgb", "intensity", "X", "" };
  sensor_msgs::PointCloud2 msg;
  const int fields = in.ConsumeIntegralInRange<int>(0, 6);
  for (int i = 0; i < fields; ++i)
  {
    sensor_msgs::PointField field;
    field.name = in.ConsumeBool() ? std::string(kNames[i % 3]) : std::string(in.PickValueInArray(kNames));
    field.offset = in.ConsumeBool() ? 4u * static_cast<std::uint32_t>(i % 3) : fuzz::consumeSize(in, 32);
    field.datatype = in.ConsumeBool() ? sensor_msgs::PointField::FLOAT32 : in.ConsumeIntegral<std::uint8_t>();
    field.count = in.ConsumeBool() ? 1u : in.ConsumeIntegral<std::uint32_t>();
    msg.fields.push_back(field);
  }
  msg.width = fuzz::consumeSize(in, 64);
  msg.height = fuzz::consumeSize(in, 64);
  msg.is_bigendian = in.ConsumeIntegral<std::uint8_t>() < 16;
  msg.point_step = in.ConsumeBool() ? 12u + in.ConsumeIntegralInRange<std::uint32_t>(0, 8) : fuzz::consumeSize(in, 64);
  msg.row_step = in.ConsumeBool() ? msg.width * msg.point_step : in.ConsumeIntegral<std::uint32_t>();
  msg.data = fuzz::claimedData(in.ConsumeRemainingBytes<std::uint8_t>(),
                               static_cast<std::size_t>(msg.row_step) * msg.height, 4);

  OrganizedCloud cloud;
  std::string why;
  if (!cloudFromPointCloud2(msg, cloud, &why))
  {
    if (why.empty())
      __builtin_trap();
    return 0;
  }
  if (cloud.points.size() != static_cast<std::size_t>(msg.width) * msg.height)
    __builtin_trap();
  bool any_valid = false;
  for (const Eigen::Vector3f& p : cloud.points)
  {
    // Invalid points are all-NaN, never half a point.
    if (!p.allFinite() && !(std::isnan(p.x()) && std::isnan(p.y()) && std::isnan(p.z())))
      __builtin_trap();
    any_valid = any_valid || p.allFinite();
  }
  if (!cloud.isOrganized())
    return 0;  // the nodelet refuses unorganized clouds
  static FloorClassifier classifier(fuzz::fuzzParams());
  fuzz::checkGrid(classifier.classify(cloud, fuzz::fuzzBaseFromCamera()), any_valid);
  return 0;
}
