#include "floor_features/openni2/depth_device.h"

#include "floor_features/common/validation.h"

#include <OpenNI.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

namespace floor_features
{
namespace openni2
{
namespace
{
// OpenNI::initialize/shutdown are process-wide; count the users.
std::mutex g_sdk_mutex;
int g_sdk_users = 0;

bool acquireSdk(std::string* error)
{
  std::lock_guard<std::mutex> lock(g_sdk_mutex);
  if (g_sdk_users == 0 && openni::OpenNI::initialize() != openni::STATUS_OK)
  {
    if (error)
      *error = std::string("OpenNI2 failed to initialize: ") + openni::OpenNI::getExtendedError();
    return false;
  }
  ++g_sdk_users;
  return true;
}

void releaseSdk()
{
  std::lock_guard<std::mutex> lock(g_sdk_mutex);
  if (g_sdk_users > 0 && --g_sdk_users == 0)
    openni::OpenNI::shutdown();
}

// PrimeSense / Kinect v1 depth camera, for drivers that report no field of view (DummyDevice, some recordings).
constexpr double kNominalHorizontalFovRad = 58.0 * M_PI / 180.0;
constexpr double kNominalVerticalFovRad = 45.0 * M_PI / 180.0;

bool usableFov(double fov_rad)
{
  return std::isfinite(fov_rad) && fov_rad > 0.0 && fov_rad < M_PI;
}

bool endsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::string DepthMode::validate() const
{
  Reasons why;
  if (width <= 0 || height <= 0 || width > 4096 || height > 4096)
    why.add() << "resolution must be within 1..4096 px (" << width << "x" << height << ")";
  if (fps <= 0 || fps > 300)
    why.add() << "frame rate must be within 1..300 Hz (" << fps << ")";
  return why.str();
}

bool DepthMode::parse(const std::string& text, DepthMode& mode, std::string* error)
{
  DepthMode parsed;
  char x = 0, at = 0;
  std::istringstream in(text);
  if (!(in >> parsed.width >> x >> parsed.height >> at >> parsed.fps) || x != 'x' || at != '@' || !in.eof())
  {
    if (error)
      *error = "depth mode '" + text + "' is not WIDTHxHEIGHT@FPS (e.g. 640x480@30)";
    return false;
  }
  const std::string why = parsed.validate();
  if (!why.empty())
  {
    if (error)
      *error = "depth mode '" + text + "': " + why;
    return false;
  }
  mode = parsed;
  return true;
}

std::string DepthMode::toString() const
{
  return std::to_string(width) + "x" + std::to_string(height) + "@" + std::to_string(fps);
}

struct DepthDevice::Impl : public openni::VideoStream::NewFrameListener,
                           public openni::OpenNI::DeviceDisconnectedListener
{
  bool sdk = false;
  openni::Device device;
  openni::VideoStream stream;
  bool stream_created = false;
  std::atomic<bool> streaming { false };
  std::atomic<bool> unplugged { false };
  std::string uri;
  std::string description;
  std::mutex callback_mutex;  // guards on_frame against stop() while the SDK thread delivers
  FrameCallback on_frame;
  double hfov_rad = 0.0;
  double vfov_rad = 0.0;
  bool fov_reported = false;
  int fps = 30;
  std::chrono::steady_clock::time_point stopped_at;

  void onNewFrame(openni::VideoStream& source) override
  {
    openni::VideoFrameRef frame;
    if (source.readFrame(&frame) != openni::STATUS_OK || !frame.isValid())
      return;
    DepthFrame out;
    out.data = static_cast<const std::uint16_t*>(frame.getData());
    out.width = frame.getWidth();
    out.height = frame.getHeight();
    out.stride_bytes = static_cast<std::size_t>(frame.getStrideInBytes());
    out.device_timestamp_us = frame.getTimestamp();
    out.horizontal_fov_rad = hfov_rad;
    out.vertical_fov_rad = vfov_rad;
    out.fov_reported = fov_reported;
    std::lock_guard<std::mutex> lock(callback_mutex);
    if (on_frame && out.data != nullptr)
      on_frame(out);
  }

  void onDeviceDisconnected(const openni::DeviceInfo* info) override
  {
    if (info != nullptr && uri == info->getUri())
      unplugged = true;
  }
};

DepthDevice::DepthDevice() : impl_(new Impl) {}

DepthDevice::~DepthDevice()
{
  close();
}

std::vector<DeviceSummary> DepthDevice::list(std::string* error)
{
  std::vector<DeviceSummary> devices;
  if (!acquireSdk(error))
    return devices;
  openni::Array<openni::DeviceInfo> infos;
  openni::OpenNI::enumerateDevices(&infos);
  for (int i = 0; i < infos.getSize(); ++i)
    devices.push_back({ infos[i].getUri(), infos[i].getName(), infos[i].getVendor() });
  releaseSdk();
  return devices;
}

bool DepthDevice::open(const std::string& device_id, std::string* error)
{
  close();
  if (!acquireSdk(error))
    return false;
  impl_->sdk = true;

  std::string uri;
  if (endsWith(device_id, ".oni"))
  {
    uri = device_id;
  }
  else
  {
    openni::Array<openni::DeviceInfo> infos;
    openni::OpenNI::enumerateDevices(&infos);
    if (infos.getSize() == 0 && (device_id.empty() || device_id[0] == '#'))
    {
      if (error)
        *error =
            "no OpenNI2 device is connected" + (device_id.empty() ? std::string() : " (asked for '" + device_id + "')");
      close();
      return false;
    }
    if (device_id.empty())
    {
      uri = infos[0].getUri();
    }
    else if (device_id[0] == '#')
    {
      const int index = std::atoi(device_id.c_str() + 1);
      if (index < 1 || index > infos.getSize())
      {
        if (error)
          *error = "device " + device_id + " asked for, " + std::to_string(infos.getSize()) + " connected";
        close();
        return false;
      }
      uri = infos[index - 1].getUri();
    }
    else
    {
      for (int i = 0; i < infos.getSize() && uri.empty(); ++i)
      {
        if (device_id == infos[i].getUri())
          uri = device_id;
      }
      for (int i = 0; i < infos.getSize() && uri.empty(); ++i)
      {
        // A serial number: open each device and ask.
        openni::Device probe;
        if (probe.open(infos[i].getUri()) != openni::STATUS_OK)
          continue;
        char serial[128] = { 0 };
        int size = sizeof(serial) - 1;
        if (probe.getProperty(ONI_DEVICE_PROPERTY_SERIAL_NUMBER, serial, &size) == openni::STATUS_OK &&
            device_id == serial)
          uri = infos[i].getUri();
        probe.close();
      }
      if (uri.empty())
      {
        // Drivers also open URIs they never enumerate (DummyDevice's "Dummy"): ask them all.
        if (impl_->device.open(device_id.c_str()) != openni::STATUS_OK)
        {
          if (error)
            *error = "no OpenNI2 device has URI or serial '" + device_id + "' (" + std::to_string(infos.getSize()) +
                     " connected)";
          close();
          return false;
        }
        uri = device_id;
      }
    }
  }

  if (!impl_->device.isValid() && impl_->device.open(uri.c_str()) != openni::STATUS_OK)
  {
    if (error)
      *error = "cannot open '" + uri + "': " + openni::OpenNI::getExtendedError();
    close();
    return false;
  }
  if (openni::PlaybackControl* playback = impl_->device.getPlaybackControl())
    playback->setRepeatEnabled(true);
  impl_->uri = uri;
  const openni::DeviceInfo& info = impl_->device.getDeviceInfo();
  impl_->description = std::string(info.getVendor()) + " " + info.getName() + " (" + uri + ")";
  impl_->unplugged = false;
  openni::OpenNI::addDeviceDisconnectedListener(impl_.get());
  return true;
}

bool DepthDevice::isOpen() const
{
  return impl_->device.isValid();
}

bool DepthDevice::disconnected() const
{
  return impl_->unplugged;
}

std::string DepthDevice::description() const
{
  return impl_->description;
}

bool DepthDevice::start(const DepthMode& mode, FrameCallback on_frame, std::string* error)
{
  if (!isOpen())
  {
    if (error)
      *error = "no device is open";
    return false;
  }
  stop();
  if (!impl_->stream_created)
  {
    if (impl_->stream.create(impl_->device, openni::SENSOR_DEPTH) != openni::STATUS_OK)
    {
      if (error)
        *error = std::string("cannot create the depth stream: ") + openni::OpenNI::getExtendedError();
      return false;
    }
    impl_->stream_created = true;
  }
  // Pick the supported millimetre mode of this size whose rate is nearest the one asked for.
  const openni::Array<openni::VideoMode>& modes = impl_->stream.getSensorInfo().getSupportedVideoModes();
  int best = -1;
  for (int i = 0; i < modes.getSize(); ++i)
  {
    if (modes[i].getResolutionX() != mode.width || modes[i].getResolutionY() != mode.height ||
        modes[i].getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM)
      continue;
    if (best < 0 || std::abs(modes[i].getFps() - mode.fps) < std::abs(modes[best].getFps() - mode.fps))
      best = i;
  }
  const openni::VideoMode current = impl_->stream.getVideoMode();
  const bool already = best >= 0 && current.getResolutionX() == modes[best].getResolutionX() &&
                       current.getResolutionY() == modes[best].getResolutionY() &&
                       current.getFps() == modes[best].getFps() &&
                       current.getPixelFormat() == modes[best].getPixelFormat();
  // Only change what differs: some drivers (DummyDevice) implement no mode change at all.
  if (best >= 0 && !already)
  {
    if (impl_->stream.setVideoMode(modes[best]) != openni::STATUS_OK)
    {
      if (error)
        *error = "the device refused depth mode " + mode.toString() + ": " + openni::OpenNI::getExtendedError();
      return false;
    }
  }
  else if (best < 0 && impl_->device.getPlaybackControl() == nullptr)
  {
    if (error)
      *error = "the device has no millimetre depth mode " + mode.toString();
    return false;
  }
  impl_->hfov_rad = impl_->stream.getHorizontalFieldOfView();
  impl_->vfov_rad = impl_->stream.getVerticalFieldOfView();
  impl_->fov_reported = usableFov(impl_->hfov_rad) && usableFov(impl_->vfov_rad);
  if (!impl_->fov_reported)
  {
    impl_->hfov_rad = kNominalHorizontalFovRad;
    impl_->vfov_rad = kNominalVerticalFovRad;
  }
  impl_->fps = best >= 0 ? modes[best].getFps() : mode.fps;
  {
    std::lock_guard<std::mutex> lock(impl_->callback_mutex);
    impl_->on_frame = std::move(on_frame);
  }
  impl_->stream.addNewFrameListener(impl_.get());
  if (impl_->stream.start() != openni::STATUS_OK)
  {
    impl_->stream.removeNewFrameListener(impl_.get());
    if (error)
      *error = std::string("cannot start the depth stream: ") + openni::OpenNI::getExtendedError();
    return false;
  }
  impl_->streaming = true;
  return true;
}

bool DepthDevice::isStreaming() const
{
  return impl_->streaming;
}

void DepthDevice::stop()
{
  if (impl_->streaming.exchange(false))
  {
    impl_->stream.removeNewFrameListener(impl_.get());
    impl_->stream.stop();
    impl_->stopped_at = std::chrono::steady_clock::now();
  }
  std::lock_guard<std::mutex> lock(impl_->callback_mutex);
  impl_->on_frame = nullptr;
}

void DepthDevice::close()
{
  stop();
  if (impl_->stream_created)
  {
    // Some drivers' stop() returns before their frame thread has seen it (DummyDevice sleeps a frame period,
    // then reads a flag in the stream object): destroying the stream, or unloading the driver with the
    // last SDK user, under that thread crashes the process. Two frame periods after stop() it has left.
    const auto quiet = impl_->stopped_at + std::chrono::microseconds(2000000 / std::max(1, impl_->fps));
    if (impl_->stopped_at.time_since_epoch().count() != 0)
      std::this_thread::sleep_until(quiet);
    impl_->stopped_at = {};
    impl_->stream.destroy();
    impl_->stream_created = false;
  }
  if (impl_->device.isValid())
  {
    openni::OpenNI::removeDeviceDisconnectedListener(impl_.get());
    impl_->device.close();
  }
  impl_->uri.clear();
  impl_->description.clear();
  if (impl_->sdk)
  {
    impl_->sdk = false;
    releaseSdk();
  }
}

}  // namespace openni2
}  // namespace floor_features
