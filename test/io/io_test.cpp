// File formats: the real frames read as the MANIFEST describes them, writers round-trip, and bad files
// (missing, truncated, corrupted, lying headers) are refused with a reason instead of crashing.
#include "floor_features/io/frame_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

namespace floor_features
{
namespace
{
const std::string kReal = std::string(FLOOR_FEATURES_TEST_DATA_DIR) + "/real/";
const std::string kGrabberPcd = kReal + "pcl_grabber_frame_20121214T142255.814212.pcd";
const std::string kGrabberTiff = kReal + "pcl_grabber_frame_20121214T142255.814212_depth.tiff";
const std::string kMilkPcd = kReal + "pcl_milk_cartoon_all_small_clorox.pcd";
const std::string kStairsPcd = kReal + "stairperc_0001_cloud.pcd";
const std::string kStairsPng = kReal + "stairperc_0001_depth.png";

std::string tempPath(const std::string& name)
{
  return ::testing::TempDir() + "floor_features_io_" + std::to_string(::getpid()) + "_" + name;
}

std::string readBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

void writeBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Why readPcdCloud refuses these bytes as a file, or kRead when it reads them.
const std::string kRead = "(read, not refused)";
std::string pcdRefusal(const std::string& bytes)
{
  const std::string path = tempPath("refusal.pcd");
  writeBytes(path, bytes);
  OrganizedCloud cloud;
  std::string error;
  const bool read = readPcdCloud(path, cloud, &error);
  std::remove(path.c_str());
  return read ? kRead : error;
}

std::size_t countFinite(const OrganizedCloud& cloud)
{
  std::size_t n = 0;
  for (const auto& p : cloud.points)
    n += p.allFinite() ? 1 : 0;
  return n;
}

// Each reader either succeeds or refuses with a reason; none may crash (ASan build catches overreads).
void expectNoCrash(const std::string& path)
{
  OrganizedCloud cloud;
  DepthImage16 depth;
  std::string error;
  if (!readPcdCloud(path, cloud, &error))
  {
    EXPECT_FALSE(error.empty());
  }
  error.clear();
  if (!readDepthImage(path, depth, &error))
  {
    EXPECT_FALSE(error.empty());
  }
  int w = 0, h = 0, c = 0;
  std::vector<std::uint8_t> data;
  error.clear();
  if (!readPng8(path, w, h, c, data, &error))
  {
    EXPECT_FALSE(error.empty());
  }
}

TEST(IoTest, ReadsTheGrabberPcdOrganized)
{
  OrganizedCloud cloud;
  std::string error;
  ASSERT_TRUE(readPcdCloud(kGrabberPcd, cloud, &error)) << error;
  EXPECT_EQ(cloud.width, 640);
  EXPECT_EQ(cloud.height, 480);
  EXPECT_TRUE(cloud.isOrganized());
  EXPECT_TRUE(error.empty());
  // A Kinect frame of a floor: most pixels return, in front of the camera, within range.
  const std::size_t finite = countFinite(cloud);
  EXPECT_GT(finite, cloud.points.size() / 2);
  for (const auto& p : cloud.points)
    if (p.allFinite())
    {
      ASSERT_GT(p.z(), 0.3f);
      ASSERT_LT(p.z(), 10.0f);
    }
}

TEST(IoTest, ReadsTheMilkCartonPcd)
{
  OrganizedCloud cloud;
  std::string error;
  ASSERT_TRUE(readPcdCloud(kMilkPcd, cloud, &error)) << error;
  EXPECT_EQ(cloud.width, 640);
  EXPECT_EQ(cloud.height, 480);
  EXPECT_GT(countFinite(cloud), cloud.points.size() / 2);
}

TEST(IoTest, StairsPcdZerosBecomeNaN)
{
  OrganizedCloud cloud;
  std::string error;
  ASSERT_TRUE(readPcdCloud(kStairsPcd, cloud, &error)) << error;
  EXPECT_EQ(cloud.width, 512);
  EXPECT_EQ(cloud.height, 424);
  const std::size_t finite = countFinite(cloud);
  EXPECT_GT(finite, 0u);
  EXPECT_LT(finite, cloud.points.size());  // the file has (0,0,0) holes
  for (const auto& p : cloud.points)
    ASSERT_FALSE(p.allFinite() && p.isZero(0.0f));
}

TEST(IoTest, GrabberTiffMatchesItsPcd)
{
  DepthImage16 depth;
  std::string error;
  ASSERT_TRUE(readDepthImage(kGrabberTiff, depth, &error)) << error;
  ASSERT_EQ(depth.width, 640);
  ASSERT_EQ(depth.height, 480);
  ASSERT_EQ(depth.data.size(), 640u * 480u);
  OrganizedCloud cloud;
  ASSERT_TRUE(readPcdCloud(kGrabberPcd, cloud, &error)) << error;
  // The same frame: the depth in mm equals the cloud's z where both have a return.
  std::size_t both = 0, agree = 0;
  for (std::size_t i = 0; i < depth.data.size(); ++i)
  {
    if (depth.data[i] == 0 || !cloud.points[i].allFinite())
      continue;
    ++both;
    agree += std::fabs(depth.data[i] * 0.001 - cloud.points[i].z()) < 0.002 ? 1 : 0;
  }
  EXPECT_GT(both, depth.data.size() / 2);
  EXPECT_GT(static_cast<double>(agree), 0.99 * static_cast<double>(both));
}

TEST(IoTest, ReadsTheStairsDepthPng)
{
  DepthImage16 depth;
  depth.depth_scale_m = 0.001;
  std::string error;
  ASSERT_TRUE(readDepthImage(kStairsPng, depth, &error)) << error;
  EXPECT_EQ(depth.width, 512);
  EXPECT_EQ(depth.height, 424);
  EXPECT_DOUBLE_EQ(depth.depth_scale_m, 0.001);
  std::size_t valid = 0;
  for (std::uint16_t v : depth.data)
    valid += (v > 300 && v < 8000) ? 1 : 0;  // Kinect v2 range [mm]
  EXPECT_GT(valid, depth.data.size() / 2);
}

TEST(IoTest, PcdRoundTripKeepsPointsAndNaN)
{
  OrganizedCloud cloud;
  cloud.width = 7;
  cloud.height = 5;
  for (int i = 0; i < 35; ++i)
    cloud.points.emplace_back(0.1f * i, -0.2f * i, 1.0f + 0.01f * i);
  cloud.points[3] = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  const std::string path = tempPath("round.pcd");
  std::string error;
  ASSERT_TRUE(writePcdCloud(path, cloud, &error)) << error;
  OrganizedCloud back;
  ASSERT_TRUE(readPcdCloud(path, back, &error)) << error;
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  for (int i = 0; i < 35; ++i)
  {
    if (i == 3)
    {
      EXPECT_FALSE(back.points[i].allFinite());
    }
    else
    {
      EXPECT_EQ(back.points[i], cloud.points[i]);
    }
  }
  std::remove(path.c_str());
}

TEST(IoTest, PcdWriterRefusesInconsistentCloud)
{
  OrganizedCloud cloud;
  cloud.width = 4;
  cloud.height = 4;
  cloud.points.resize(3);
  std::string error;
  EXPECT_FALSE(writePcdCloud(tempPath("bad.pcd"), cloud, &error));
  EXPECT_FALSE(error.empty());
}

TEST(IoTest, DepthPngRoundTrip)
{
  DepthImage16 depth;
  depth.width = 33;
  depth.height = 17;
  for (int i = 0; i < 33 * 17; ++i)
    depth.data.push_back(static_cast<std::uint16_t>(i * 97 % 65536));
  const std::string path = tempPath("depth.png");
  std::string error;
  ASSERT_TRUE(writeDepthPng16(path, depth, &error)) << error;
  DepthImage16 back;
  back.depth_scale_m = 0.0001;
  ASSERT_TRUE(readDepthImage(path, back, &error)) << error;
  EXPECT_EQ(back.width, 33);
  EXPECT_EQ(back.height, 17);
  EXPECT_EQ(back.data, depth.data);
  EXPECT_DOUBLE_EQ(back.depth_scale_m, 0.0001);  // left as the caller set it
  // A 16-bit depth PNG is not an 8-bit image.
  int w, h, c;
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(readPng8(path, w, h, c, bytes, &error));  // stripped to 8 bits, still readable
  EXPECT_EQ(c, 1);
  std::remove(path.c_str());
}

TEST(IoTest, Png8RoundTripGreyAndRgb)
{
  std::vector<std::uint8_t> grey(12 * 9), rgb(12 * 9 * 3);
  for (std::size_t i = 0; i < grey.size(); ++i)
    grey[i] = static_cast<std::uint8_t>(i % 5);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    rgb[i] = static_cast<std::uint8_t>(i * 7);
  const std::string grey_path = tempPath("grey.png");
  const std::string rgb_path = tempPath("rgb.png");
  std::string error;
  ASSERT_TRUE(writePngGray8(grey_path, 12, 9, grey.data(), &error)) << error;
  ASSERT_TRUE(writePngRgb8(rgb_path, 12, 9, rgb.data(), &error)) << error;
  int w = 0, h = 0, c = 0;
  std::vector<std::uint8_t> back;
  ASSERT_TRUE(readPng8(grey_path, w, h, c, back, &error)) << error;
  EXPECT_EQ(w, 12);
  EXPECT_EQ(h, 9);
  EXPECT_EQ(c, 1);
  EXPECT_EQ(back, grey);
  ASSERT_TRUE(readPng8(rgb_path, w, h, c, back, &error)) << error;
  EXPECT_EQ(c, 3);
  EXPECT_EQ(back, rgb);
  // An 8-bit grey PNG is not a depth image.
  DepthImage16 depth;
  EXPECT_FALSE(readDepthImage(grey_path, depth, &error));
  EXPECT_NE(error.find("16-bit"), std::string::npos) << error;
  std::remove(grey_path.c_str());
  std::remove(rgb_path.c_str());
}

TEST(IoTest, WritersRefuseEmptyImagesAndBadPaths)
{
  std::string error;
  EXPECT_FALSE(writePngGray8(tempPath("e.png"), 0, 5, nullptr, &error));
  EXPECT_FALSE(error.empty());
  std::uint8_t pixel = 0;
  EXPECT_FALSE(writePngGray8("/nonexistent/dir/x.png", 1, 1, &pixel, &error));
  EXPECT_FALSE(error.empty());
  DepthImage16 depth;
  depth.width = 2;
  depth.height = 2;
  depth.data.resize(3);
  EXPECT_FALSE(writeDepthPng16(tempPath("d.png"), depth, &error));
}

TEST(IoTest, MissingAndEmptyFilesAreRefused)
{
  OrganizedCloud cloud;
  DepthImage16 depth;
  std::string error;
  EXPECT_FALSE(readPcdCloud("/nonexistent.pcd", cloud, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(readDepthImage("/nonexistent.png", depth, &error));
  EXPECT_FALSE(error.empty());
  const std::string empty = tempPath("empty");
  writeBytes(empty, "");
  EXPECT_FALSE(readPcdCloud(empty, cloud, &error));
  EXPECT_FALSE(readDepthImage(empty, depth, &error));
  std::remove(empty.c_str());
}

TEST(IoTest, LyingPcdHeadersAreRefusedBeforeAllocation)
{
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  std::string why = pcdRefusal(head + "WIDTH 100000\nHEIGHT 100000\nPOINTS 10000000000\nDATA binary\n");
  EXPECT_NE(why.find("implausible"), std::string::npos) << why;
  why = pcdRefusal(head + "WIDTH 640\nHEIGHT 480\nPOINTS 307200\nDATA binary\n" + std::string(1000, '\0'));
  EXPECT_NE(why.find("truncated"), std::string::npos) << why;
  EXPECT_NE(pcdRefusal(head + "WIDTH 640\nHEIGHT 480\nPOINTS 307200\nDATA binary_compressed\n" +
                       std::string("\x10\x00\x00\x00\xff\xff\xff\x7f", 8) + std::string(16, 'a')),
            kRead);
  EXPECT_NE(pcdRefusal(head + "WIDTH 2\nHEIGHT 2\nPOINTS 4\nDATA ascii\n1 2 3\nfoo bar baz\n"), kRead);
  why = pcdRefusal(
      "VERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n"
      "DATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_NE(why.find("x, y and z"), std::string::npos) << why;
}

// PCL reads header lines after DATA too, each overriding the last, and matches keys by prefix: a file that
// repeats its header after DATA with other sizes (a fuzzer found one that made PCL allocate 48 GB) is
// refused, and a prefixed key is read as PCL reads it.
TEST(IoTest, HeaderLinesAfterDataAreRefused)
{
  const std::string head =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n";
  std::string why = pcdRefusal(head + "SIZE 4 4 4000\n1 2 3\n4 5 6\n");
  EXPECT_NE(why.find("after DATA"), std::string::npos) << why;
  why = pcdRefusal(head + "\n\n  WIDTHS 9\n1 2 3\n4 5 6\n");
  EXPECT_NE(why.find("after DATA"), std::string::npos) << why;
  // SIZEX is SIZE to PCL: a bad value there is refused, not ignored.
  why = pcdRefusal(
      "VERSION 0.7\nFIELDS x y z\nSIZEX -4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n"
      "DATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_NE(why.find("bad SIZEX"), std::string::npos) << why;
  // PCL sizes the body at POINTS with the lines read so far: a SIZE or COUNT after it, or a second one,
  // would make it write past what it allocated.
  why = pcdRefusal(
      "VERSION 0.7\nFIELDS x y z\nPOINTS 2\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "DATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_NE(why.find("out of order"), std::string::npos) << why;
  why = pcdRefusal(
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 5 5 5\nSIZE 4 4 4\nWIDTH 2\n"
      "HEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_NE(why.find("repeated"), std::string::npos) << why;
  // And the good file reads.
  EXPECT_EQ(pcdRefusal(head + "1 2 3\n4 5 6\n"), kRead);
}

TEST(IoTest, AsciiPcdUnorganizedIsRead)
{
  const std::string path = tempPath("ascii.pcd");
  writeBytes(path,
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\n"
             "DATA ascii\n1 2 3\n4 5 6\nnan nan nan\n");
  OrganizedCloud cloud;
  std::string error;
  ASSERT_TRUE(readPcdCloud(path, cloud, &error)) << error;
  EXPECT_EQ(cloud.height, 1);
  EXPECT_FALSE(cloud.isOrganized());
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_FALSE(cloud.points[2].allFinite());
  std::remove(path.c_str());
}

TEST(IoTest, TruncatedRealFilesAreRefused)
{
  for (const std::string& source : { kGrabberPcd, kStairsPcd, kGrabberTiff, kStairsPng })
  {
    const std::string bytes = readBytes(source);
    ASSERT_FALSE(bytes.empty()) << source;
    for (double fraction : { 0.001, 0.01, 0.1, 0.5, 0.9, 0.99 })
    {
      const std::string path = tempPath("truncated");
      writeBytes(path, bytes.substr(0, static_cast<std::size_t>(fraction * bytes.size())));
      OrganizedCloud cloud;
      DepthImage16 depth;
      std::string error;
      EXPECT_FALSE(readPcdCloud(path, cloud, &error) || readDepthImage(path, depth, &error))
          << source << " cut at " << fraction;
      EXPECT_FALSE(error.empty());
      expectNoCrash(path);
      std::remove(path.c_str());
    }
  }
}

TEST(IoTest, CorruptedFilesNeverCrash)
{
  // Deterministic byte flips in headers and bodies: each reader succeeds or refuses with a reason.
  std::mt19937 random(42);
  for (const std::string& source : { kStairsPcd, kGrabberTiff, kStairsPng, kMilkPcd })
  {
    const std::string original = readBytes(source);
    // FLOOR_FEATURES_IO_FUZZ_TRIALS raises the count for a longer local run.
    const char* env_trials = std::getenv("FLOOR_FEATURES_IO_FUZZ_TRIALS");
    const int trials = env_trials ? std::max(1, std::atoi(env_trials)) : 12;
    for (int trial = 0; trial < trials; ++trial)
    {
      std::string bytes = original;
      const std::size_t region = trial % 2 == 0 ? std::min<std::size_t>(bytes.size(), 600) : bytes.size();
      std::uniform_int_distribution<std::size_t> where(0, region - 1);
      std::uniform_int_distribution<int> value(0, 255);
      for (int k = 0; k < 1 + trial % 16; ++k)
        bytes[where(random)] = static_cast<char>(value(random));
      const std::string path = tempPath("corrupt");
      writeBytes(path, bytes);
      expectNoCrash(path);
      std::remove(path.c_str());
    }
  }
  const std::string path = tempPath("random");
  std::string noise(4096, '\0');
  for (char& c : noise)
    c = static_cast<char>(random() & 0xff);
  for (const std::string& magic : { std::string("\x89PNG\r\n\x1a\n", 8), std::string("II*\0", 4),
                                    std::string("MM\0*", 4), std::string("VERSION 0.7\nDATA binary\n") })
  {
    writeBytes(path, magic + noise);
    expectNoCrash(path);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace floor_features
