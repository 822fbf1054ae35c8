// A small wrapper around the OpenNI2 SDK's depth stream. It knows nothing of ROS, and OpenNI's headers
// stay in its .cpp. Frames arrive on the SDK's thread through a callback.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace floor_features
{
namespace openni2
{
/// Depth stream mode.
struct DepthMode
{
  int width = 640;   ///< [px]
  int height = 480;  ///< [px]
  int fps = 30;      ///< [Hz]

  /// Empty when usable, else what is wrong.
  std::string validate() const;
  /// Parses "WIDTHxHEIGHT@FPS", e.g. "640x480@30".
  static bool parse(const std::string& text, DepthMode& mode, std::string* error);
  std::string toString() const;
};

/// One depth frame, valid only during the callback. Depth in millimetres, 0 = no return.
struct DepthFrame
{
  const std::uint16_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::size_t stride_bytes = 0;
  std::uint64_t device_timestamp_us = 0;
  double horizontal_fov_rad = 0.0;  ///< [rad] the device's, or the nominal PrimeSense one when it reports none
  double vertical_fov_rad = 0.0;    ///< [rad]
  bool fov_reported = false;        ///< false: the fields of view above are the nominal 58 x 45 deg
};

struct DeviceSummary
{
  std::string uri;
  std::string name;
  std::string vendor;
};

class DepthDevice
{
public:
  using FrameCallback = std::function<void(const DepthFrame&)>;

  DepthDevice();
  ~DepthDevice();
  DepthDevice(const DepthDevice&) = delete;
  DepthDevice& operator=(const DepthDevice&) = delete;

  /// The devices OpenNI2 sees now (empty, and why, when it cannot say).
  static std::vector<DeviceSummary> list(std::string* error);

  /// `device_id`: "" = the first device, "#N" = the N-th (1-based), a URI (also one no driver enumerates,
  /// e.g. DummyDevice's "Dummy"), a serial number, or a path to an .oni recording (replayed in a loop).
  /// Never blocks waiting for a device.
  bool open(const std::string& device_id, std::string* error);
  bool isOpen() const;
  /// True once the SDK reported the open device as unplugged.
  bool disconnected() const;
  std::string description() const;

  /// Starts the depth stream in `mode` (the closest supported mode with the same size) and calls
  /// `on_frame` on the SDK's thread for every frame.
  bool start(const DepthMode& mode, FrameCallback on_frame, std::string* error);
  bool isStreaming() const;
  void stop();
  void close();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace openni2
}  // namespace floor_features
