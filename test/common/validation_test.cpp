// validation.h: the reasons a validate() gives, joined.
#include "floor_features/common/validation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace floor_features
{
namespace
{
TEST(Reasons, NoneIsEmpty)
{
  Reasons why;
  why.check(true, "never said");
  EXPECT_EQ(why.str(), "");
}

TEST(Reasons, JoinedWithoutATrailingSeparator)
{
  Reasons why;
  why.check(false, "a must be > 0");
  EXPECT_EQ(why.str(), "a must be > 0");
  why.check(true, "never said");
  why.add() << "b must be in 0..1 (" << 2 << ")";
  why.check(std::nan("") > 0.0, "c must be > 0");  // NaN fails a condition written as what must hold
  EXPECT_EQ(why.str(), "a must be > 0; b must be in 0..1 (2); c must be > 0");
}

TEST(Reasons, PositiveNotNegativeAndParts)
{
  Reasons why;
  why.positive(1.0, "a");
  why.notNegative(0.0, "b");
  EXPECT_TRUE(why.empty());
  why.include("");
  EXPECT_TRUE(why.empty());
  why.positive(0.0, "a");
  why.notNegative(std::nan(""), "b");
  why.include("c must be > 0; d must be > 0");
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(why.str(), "a must be positive (0); b must not be negative; c must be > 0; d must be > 0");
}

}  // namespace
}  // namespace floor_features
