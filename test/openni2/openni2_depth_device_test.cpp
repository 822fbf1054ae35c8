// The OpenNI2 wrapper without camera hardware: depth mode parsing and validation, the no-device path, and
// real frames from OpenNI2's DummyDevice driver (Debian's libopenni2-0 ships it; it opens the URI "Dummy"
// and streams 320x240 @ 30 Hz, row 0 at 2000 mm) through the frame -> Image/CameraInfo conversion.
#include "floor_features/openni2/depth_device.h"
#include "floor_features/ros/conversions.h"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>

namespace floor_features
{
namespace openni2
{
namespace
{
// Frames handed over from the SDK's thread: a copy of the first one, converted to messages there.
struct Received
{
  std::mutex mutex;
  std::condition_variable arrived;
  int frames = 0;
  sensor_msgs::ImagePtr image;
  sensor_msgs::CameraInfoPtr info;
  bool fov_reported = true;

  DepthDevice::FrameCallback callback()
  {
    return [this](const DepthFrame& frame)
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (frames++ == 0)
      {
        image = depthImageFromBuffer(frame.data, frame.width, frame.height, frame.stride_bytes, ros::Time(1.0), "cam");
        info = cameraInfoFromFieldOfView(frame.width, frame.height, frame.horizontal_fov_rad, frame.vertical_fov_rad,
                                         ros::Time(1.0), "cam");
        fov_reported = frame.fov_reported;
      }
      arrived.notify_all();
    };
  }

  bool waitFor(int count)
  {
    std::unique_lock<std::mutex> lock(mutex);
    return arrived.wait_for(lock, std::chrono::seconds(10), [&] { return frames >= count; });
  }
};

std::uint16_t pixel(const sensor_msgs::Image& image, int u, int v)
{
  std::uint16_t value;
  std::memcpy(&value, &image.data[v * image.step + 2 * u], 2);
  return value;
}
}  // namespace

TEST(DepthMode, ParsesWidthHeightAndRate)
{
  DepthMode mode;
  std::string error;
  ASSERT_TRUE(DepthMode::parse("320x240@60", mode, &error)) << error;
  EXPECT_EQ(mode.width, 320);
  EXPECT_EQ(mode.height, 240);
  EXPECT_EQ(mode.fps, 60);
  EXPECT_EQ(mode.toString(), "320x240@60");
  EXPECT_EQ(DepthMode().toString(), "640x480@30");
  EXPECT_EQ(DepthMode().validate(), "");
}

TEST(DepthMode, RefusesMalformedTextAndKeepsTheMode)
{
  for (const char* text : { "", "640x480", "640*480@30", "640x480@30fps", "x480@30", "640x480@", "640 480 30" })
  {
    DepthMode mode;
    mode.width = 7;
    std::string error;
    EXPECT_FALSE(DepthMode::parse(text, mode, &error)) << text;
    EXPECT_NE(error.find("WIDTHxHEIGHT@FPS"), std::string::npos) << error;
    EXPECT_EQ(mode.width, 7) << "a refused text must not change the mode";
  }
}

TEST(DepthMode, RefusesImplausibleValuesWithTheReason)
{
  DepthMode mode;
  std::string error;
  EXPECT_FALSE(DepthMode::parse("0x480@30", mode, &error));
  EXPECT_NE(error.find("resolution"), std::string::npos) << error;
  EXPECT_FALSE(DepthMode::parse("640x480@0", mode, &error));
  EXPECT_NE(error.find("frame rate"), std::string::npos) << error;
  EXPECT_FALSE(DepthMode::parse("640x-480@30", mode, &error));
  EXPECT_FALSE(DepthMode::parse("8192x480@30", mode, &error));
  DepthMode both;
  both.width = -1;
  both.fps = 1000;
  const std::string why = both.validate();
  EXPECT_NE(why.find("resolution"), std::string::npos) << why;
  EXPECT_NE(why.find("frame rate"), std::string::npos) << why;
}

TEST(DepthDevice, NoSuchDeviceFailsAtOnceWithTheReason)
{
  DepthDevice device;
  std::string error;
  const auto begin = std::chrono::steady_clock::now();
  EXPECT_FALSE(device.open("NO-SUCH-SERIAL-0000", &error));
  // "Never blocks waiting for a device": generous bound, only a hang fails it.
  EXPECT_LT(std::chrono::steady_clock::now() - begin, std::chrono::seconds(10));
  EXPECT_NE(error.find("NO-SUCH-SERIAL-0000"), std::string::npos) << error;
  EXPECT_FALSE(device.isOpen());
  EXPECT_FALSE(device.start(
      DepthMode(), [](const DepthFrame&) {}, &error));
  EXPECT_EQ(error, "no device is open");
  EXPECT_FALSE(device.open("#3", &error));
  EXPECT_FALSE(device.open("/no/such/recording.oni", &error));
  EXPECT_NE(error.find("/no/such/recording.oni"), std::string::npos) << error;
}

TEST(DepthDevice, DummyDeviceFramesBecomeImageAndCameraInfo)
{
  DepthDevice device;
  std::string error;
  ASSERT_TRUE(device.open("Dummy", &error)) << error;
  EXPECT_NE(device.description().find("Dummy"), std::string::npos) << device.description();

  // The dummy has one mode; another size is refused with the reason, not silently changed.
  EXPECT_FALSE(device.start(
      DepthMode(), [](const DepthFrame&) {}, &error));
  EXPECT_NE(error.find("640x480@30"), std::string::npos) << error;
  EXPECT_FALSE(device.isStreaming());

  DepthMode mode;
  mode.width = 320;
  mode.height = 240;
  Received received;
  ASSERT_TRUE(device.start(mode, received.callback(), &error)) << error;
  EXPECT_TRUE(device.isStreaming());
  ASSERT_TRUE(received.waitFor(3)) << "no frames from the DummyDevice";
  device.stop();
  EXPECT_FALSE(device.isStreaming());

  std::lock_guard<std::mutex> lock(received.mutex);
  const sensor_msgs::Image& image = *received.image;
  EXPECT_EQ(image.encoding, sensor_msgs::image_encodings::TYPE_16UC1);
  EXPECT_EQ(image.width, 320u);
  EXPECT_EQ(image.height, 240u);
  EXPECT_EQ(image.step, 640u);
  ASSERT_EQ(image.data.size(), 640u * 240u);
  EXPECT_EQ(image.header.frame_id, "cam");
  // The DummyDevice's picture: row 0 at 2000 mm; elsewhere no return (0) but a small disc near 1000 mm.
  for (int u = 0; u < 320; u += 53)
    EXPECT_EQ(pixel(image, u, 0), 2000) << u;
  EXPECT_EQ(pixel(image, 300, 230), 0);

  // The dummy reports no field of view: the nominal one keeps camera_info a usable pinhole.
  EXPECT_FALSE(received.fov_reported);
  const sensor_msgs::CameraInfo& info = *received.info;
  EXPECT_EQ(info.width, 320u);
  EXPECT_EQ(info.height, 240u);
  EXPECT_NEAR(info.K[0], 160.0 / std::tan(0.5 * 58.0 * M_PI / 180.0), 1e-6);
  EXPECT_NEAR(info.K[4], 120.0 / std::tan(0.5 * 45.0 * M_PI / 180.0), 1e-6);
  EXPECT_DOUBLE_EQ(info.K[2], 159.5);
  EXPECT_EQ(info.header.stamp, image.header.stamp);
}

TEST(DepthDevice, ClosedDeviceReopensAndStreamsAgain)
{
  // What the nodelet does after an unplug: close, open the same id again, start again.
  DepthDevice device;
  DepthMode mode;
  mode.width = 320;
  mode.height = 240;
  for (int round = 0; round < 3; ++round)
  {
    std::string error;
    ASSERT_TRUE(device.open("Dummy", &error)) << round << ": " << error;
    Received received;
    ASSERT_TRUE(device.start(mode, received.callback(), &error)) << round << ": " << error;
    EXPECT_TRUE(received.waitFor(2)) << round;
    device.close();
    EXPECT_FALSE(device.isOpen());
    EXPECT_FALSE(device.isStreaming());
    // No callback after close().
    int frames = 0;
    {
      std::lock_guard<std::mutex> lock(received.mutex);
      frames = received.frames;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::lock_guard<std::mutex> lock(received.mutex);
    EXPECT_EQ(received.frames, frames) << round;
  }
}

}  // namespace openni2
}  // namespace floor_features
