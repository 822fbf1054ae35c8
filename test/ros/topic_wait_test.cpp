// An input topic nothing arrives on (topic_wait.h): when the warning comes, what it names, when it stops. No master
// needed: the clock is passed in.
#include "floor_features/ros/topic_wait.h"

#include <gtest/gtest.h>

#include <string>

namespace floor_features
{
namespace
{
constexpr double kWarnAfterS = 5.0;
constexpr double kPeriodS = 30.0;
const char* const kTopic = "/camera/depth/image_rect_raw";
const char* const kHint = "check depth_topic";

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

TEST(TopicWait, SilentBeforeTheDelayThenNamesTopicPublishersAndHint)
{
  TopicWait wait(kWarnAfterS, kPeriodS);
  wait.subscribed(kTopic, kHint, 100.0);
  EXPECT_TRUE(wait.waiting());
  EXPECT_EQ(wait.check(104.9, 0), "");
  const std::string warning = wait.check(105.0, 0);
  EXPECT_TRUE(contains(warning, kTopic)) << warning;
  EXPECT_TRUE(contains(warning, "no publisher")) << warning;
  EXPECT_TRUE(contains(warning, "in the 5 s")) << warning;
  EXPECT_TRUE(contains(warning, kHint)) << warning;
}

TEST(TopicWait, RepeatsEveryPeriodAndCountsPublishers)
{
  TopicWait wait(kWarnAfterS, kPeriodS);
  wait.subscribed(kTopic, kHint, 0.0);
  EXPECT_NE(wait.check(5.0, 0), "");
  EXPECT_EQ(wait.check(6.0, 0), "");
  EXPECT_EQ(wait.check(34.9, 0), "");
  const std::string again = wait.check(35.0, 2);
  EXPECT_TRUE(contains(again, "2 publishers, but nothing arrived")) << again;
  EXPECT_TRUE(contains(again, "in the 35 s")) << again;
  EXPECT_TRUE(contains(wait.check(65.0, 1), "1 publisher, but")) << "one publisher, singular";
}

TEST(TopicWait, AMessageEndsTheWaitUntilSubscribedAgain)
{
  TopicWait wait(kWarnAfterS, kPeriodS);
  wait.subscribed(kTopic, kHint, 0.0);
  wait.received();
  EXPECT_FALSE(wait.waiting());
  EXPECT_EQ(wait.check(100.0, 0), "");
  // A lazy nodelet that subscribes again waits again, from then.
  wait.subscribed("/other", kHint, 200.0);
  EXPECT_TRUE(wait.waiting());
  EXPECT_EQ(wait.check(204.0, 0), "");
  EXPECT_TRUE(contains(wait.check(205.0, 0), "/other"));
}

TEST(TopicWait, NothingToSayWhileUnsubscribed)
{
  TopicWait wait(kWarnAfterS, kPeriodS);
  EXPECT_EQ(wait.check(100.0, 0), "") << "never subscribed";
  wait.subscribed(kTopic, kHint, 0.0);
  wait.unsubscribed();
  EXPECT_FALSE(wait.waiting());
  EXPECT_EQ(wait.check(100.0, 0), "");
}

}  // namespace
}  // namespace floor_features
