// The depth subscription's transport policy (depth_image_input.h): which transport is used and on which topic, and
// what a missing plugin says. No master needed (the subscription itself is the rostests').
#include "floor_features/ros/depth_image_input.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace floor_features
{
namespace
{
TEST(DepthImageInput, RawIsTheBaseTopicOthersAddTheirSuffix)
{
  EXPECT_EQ(transportTopic("/camera/depth/image_raw", "raw"), "/camera/depth/image_raw");
  EXPECT_EQ(transportTopic("/camera/depth/image_raw", "compressedDepth"), "/camera/depth/image_raw/compressedDepth");
}

TEST(DepthImageInput, AnInstalledTransportIsUsed)
{
  std::string error = "untouched";
  EXPECT_EQ(chooseTransport("compressedDepth", { "raw", "compressed", "compressedDepth" }, &error), "compressedDepth");
  EXPECT_EQ(error, "untouched");
  EXPECT_EQ(chooseTransport("raw", { "raw" }, nullptr), "raw");
}

TEST(DepthImageInput, AMissingTransportFallsBackToRawNamingWhatIsInstalled)
{
  std::string error;
  EXPECT_EQ(chooseTransport("compressedDepth", { "raw", "theora" }, &error), "raw");
  EXPECT_NE(error.find("'compressedDepth' is not installed"), std::string::npos) << error;
  EXPECT_NE(error.find("installed: raw, theora"), std::string::npos) << error;
  EXPECT_NE(error.find("using raw"), std::string::npos) << error;
  chooseTransport("raw", {}, &error);
  EXPECT_NE(error.find("installed: none"), std::string::npos) << error;
}

}  // namespace
}  // namespace floor_features
