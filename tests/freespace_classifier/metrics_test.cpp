#include "freespace/classifier/metrics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace autochroma::freespace {
namespace {

TEST(Metrics, ConfusionCountsByHand) {
  const std::vector<uint8_t> predicted{1, 1, 0, 0, 1, 0};
  const std::vector<uint8_t> truth{1, 0, 1, 0, 1, 0};
  auto c = countConfusion(predicted, truth);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.value(), (Confusion{2, 1, 1, 2}));
  EXPECT_DOUBLE_EQ(c.value().precision(), 2.0 / 3.0);  // eq. 9
  EXPECT_DOUBLE_EQ(c.value().recall(), 2.0 / 3.0);     // eq. 10
  EXPECT_DOUBLE_EQ(c.value().f(), 2.0 / 3.0);          // eq. 11
  // Skipping the false positive (say, the robot's own body).
  const std::vector<uint8_t> dont_care{0, 1, 0, 0, 0, 0};
  auto d = countConfusion(predicted, truth, dont_care);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value(), (Confusion{2, 0, 1, 2}));
  EXPECT_DOUBLE_EQ(d.value().precision(), 1.0);
  EXPECT_DOUBLE_EQ(d.value().f(), 2.0 * (2.0 / 3.0) / (1.0 + 2.0 / 3.0));  // 0.8
  EXPECT_DOUBLE_EQ(d.value().f(), 0.8);
}

TEST(Metrics, ZeroOverZeroCases) {
  const Confusion nothing{};  // no pixels at all
  EXPECT_EQ(nothing.precision(), 1.0);
  EXPECT_EQ(nothing.recall(), 1.0);
  EXPECT_EQ(nothing.f(), 1.0);
  const Confusion none_claimed_none_there{0, 0, 0, 10};
  EXPECT_EQ(none_claimed_none_there.f(), 1.0);
  const Confusion none_claimed{0, 0, 5, 10};  // tp + fp = 0
  EXPECT_EQ(none_claimed.precision(), 1.0);
  EXPECT_EQ(none_claimed.recall(), 0.0);
  EXPECT_EQ(none_claimed.f(), 0.0);
  const Confusion none_there{0, 5, 0, 10};  // tp + fn = 0
  EXPECT_EQ(none_there.precision(), 0.0);
  EXPECT_EQ(none_there.recall(), 1.0);
  EXPECT_EQ(none_there.f(), 0.0);
  const Confusion all_wrong{0, 3, 4, 0};  // precision + recall = 0
  EXPECT_EQ(all_wrong.f(), 0.0);
}

TEST(Metrics, RefusesMismatchedSizes) {
  const std::vector<uint8_t> a(4);
  const std::vector<uint8_t> b(5);
  auto c = countConfusion(a, b);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().find("truth"), std::string::npos);
  auto d = countConfusion(a, a, b);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("dont_care"), std::string::npos);
}

}  // namespace
}  // namespace autochroma::freespace
