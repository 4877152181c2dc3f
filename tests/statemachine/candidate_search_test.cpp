// TargetRegionFound's visual feedback on synthetic frames: the search finds a
// uniform object beside a wrong prediction, and finds nothing in a uniform
// wall, however still its pixels are.
#include "color_learning/candidate_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace autochroma::color_learning {
namespace {

hal::Frame wall(uint8_t y) {
  hal::Frame f(208, 160);
  for (int r = 0; r < 160; ++r)
    for (int x = 0; x < 208; ++x) {
      uint8_t* p = f.pixel(x, r);
      p[0] = y;
      p[1] = 128;
      p[2] = 128;
    }
  return f;
}

void paint(hal::Frame& f, const planning::ImageBox& b, uint8_t y, uint8_t cb, uint8_t cr) {
  for (int r = b.y0; r < b.y1; ++r)
    for (int x = b.x0; x < b.x1; ++x) {
      uint8_t* p = f.pixel(x, r);
      p[0] = y;
      p[1] = cb;
      p[2] = cr;
    }
}

vision::LabelImage unlabelled() {
  vision::LabelImage labels(208, 160);
  for (int y = 0; y < 160; ++y)
    std::fill_n(labels.row(y), 208, vision::kUnlabeled);
  return labels;
}

TEST(CandidateSearch, SlidesOntoTheObjectBesideAWrongPrediction) {
  hal::Frame f = wall(150);
  const planning::ImageBox object{110, 60, 140, 90};
  paint(f, object, 180, 40, 150);  // a yellow patch
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  // Predicted 15 px left and 5 px up of where it is.
  const CandidateMatch m = search.refine({95, 55, 125, 85}, {});
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.box.x0, object.x0, 4);
  EXPECT_NEAR(m.box.y0, object.y0, 4);
  EXPECT_LT(m.sigma, 1.0);
}

TEST(CandidateSearch, AUniformWallIsNoCandidate) {
  const hal::Frame f = wall(150);
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  EXPECT_FALSE(search.refine({95, 55, 125, 85}, {}).found);
}

TEST(CandidateSearch, LabelledPixelsAreNotSearched) {
  hal::Frame f = wall(150);
  paint(f, {110, 60, 140, 90}, 180, 40, 150);
  vision::LabelImage labels = unlabelled();
  for (int y = 60; y < 90; ++y)
    std::fill_n(labels.row(y) + 110, 30, vision::Label{1});  // already a colour
  CandidateSearch search;
  search.prepare(f.view(), labels);
  const CandidateMatch m = search.refine({95, 55, 125, 85}, {});
  EXPECT_FALSE(m.found && m.box.x0 >= 105 && m.box.x0 <= 115) << "it picked the known colour";
}

}  // namespace
}  // namespace autochroma::color_learning
