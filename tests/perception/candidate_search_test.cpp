// TargetRegionFound's visual feedback on synthetic frames: the search finds a
// uniform object beside a wrong prediction, and finds nothing in a uniform
// wall, however still its pixels are.
#include "perception/candidate_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace autochroma::perception {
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

TEST(CandidateSearch, WallAboveTheFloorIsNoCandidateThoughItsRingDiffers) {
  // The room's wall over a green floor, the object predicted where only wall
  // is: the box's ring as a whole differs (the floor below), but its other
  // three sides are the same wall. Before each side was checked, such boxes
  // were sampled and the wall learnt as the robot's red.
  hal::Frame f = wall(150);
  paint(f, {0, 90, 208, 160}, 90, 90, 80);  // floor
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  const CandidateMatch m = search.refine({100, 50, 160, 90}, {});
  EXPECT_FALSE(m.found) << "it took the wall at " << m.box.x0 << "," << m.box.y0;
  // With the side check switched off the same frame gives a candidate: the
  // test above is of the side check, not of the search failing anyway.
  CandidateSearchParams ring_only;
  ring_only.side_share = 0.0;
  EXPECT_TRUE(search.refine({100, 50, 160, 90}, ring_only).found);
}

TEST(CandidateSearch, AnObjectOnTheFloorStandsOutOnEverySide) {
  hal::Frame f = wall(150);
  paint(f, {0, 90, 208, 160}, 90, 90, 80);
  const planning::ImageBox object{120, 60, 150, 90};  // standing on the floor
  paint(f, object, 70, 110, 200);                     // red
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  const CandidateMatch m = search.refine({110, 55, 140, 85}, {});
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.box.x0, object.x0, 3);
  EXPECT_NEAR(m.box.y0, object.y0, 3);
}

TEST(CandidateSearch, FindsABandAWholeBoxWidthAndMoreOffThePrediction) {
  // Position and heading error together put a beacon band, predicted 27 px
  // wide and seen 30, 32 px off the prediction.
  hal::Frame f = wall(150);
  const planning::ImageBox band{76, 45, 106, 70};
  paint(f, band, 120, 150, 190);
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  const CandidateMatch m = search.refine({110, 45, 137, 70}, {});
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.box.x0, band.x0, 3);
  EXPECT_LE(m.box.x1, band.x1);
  EXPECT_LT(m.sigma, 1.0) << "a box straddling band and wall";
}

TEST(CandidateSearch, AWideBoxIsSearchedAQuarterOfTheImageNotItsWidth) {
  // A wide prediction over plain wall, and an unlearnt object of its size
  // 90 px away. Pose error moves a wide object no further than a narrow one:
  // 1.5 widths of a 118 px border strip swept the whole image and settled on
  // the goal beside it.
  hal::Frame f = wall(150);
  paint(f, {110, 60, 170, 80}, 90, 200, 100);
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  const CandidateMatch m = search.refine({20, 60, 80, 80}, {});
  EXPECT_FALSE(m.found && m.box.x0 > 100) << "it reached 90 px for a 60 px box";
  CandidateSearchParams by_width;
  by_width.max_shift_fraction = 10.0;
  const CandidateMatch far = search.refine({20, 60, 80, 80}, by_width);
  ASSERT_TRUE(far.found) << "the premise: by its width alone the search reaches it";
  EXPECT_NEAR(far.box.x0, 110, 8) << "within a step (7 px) of it";
}

TEST(CandidateSearch, AWallMayRunOnIntoItsNeighbourAtItsEnds) {
  // A border segment's box inside a longer strip of the same white: above and
  // below it differs, at its ends it does not.
  hal::Frame f = wall(150);
  paint(f, {0, 100, 208, 160}, 90, 90, 80);
  paint(f, {0, 84, 208, 100}, 200, 128, 128);
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  CandidateSearchParams face;
  face.open_ends = true;
  EXPECT_TRUE(search.refine({50, 84, 150, 100}, face).found);
  EXPECT_FALSE(search.refine({50, 84, 150, 100}, {}).found) << "an object must stand out all round";
}

TEST(CandidateSearch, AReferenceColourPicksItsBandUnderOtherLight) {
  // A beacon: a pink band over a yellow one, both unlabelled, the prediction
  // on the pink one (the pose is a band's height off). Refining yellow,
  // learnt elsewhere at twice this light, the search must take the yellow
  // band, though the pink one is as uniform and nearer the prediction.
  hal::Frame f = wall(150);
  const planning::ImageBox pink{100, 40, 124, 64};
  const planning::ImageBox yellow{100, 64, 124, 88};
  paint(f, pink, 70, 120, 170);   // Cb - 128 = -8, Cr - 128 = 42
  paint(f, yellow, 80, 88, 136);  // -40, 8: half of the reference's
  const vision::LabelImage labels = unlabelled();
  CandidateSearch search;
  search.prepare(f.view(), labels);
  const planning::ImageBox predicted{100, 44, 124, 68};
  CandidateSearchParams params;
  params.search_y = 1.0;
  {
    SCOPED_TRACE("no reference: the nearer band");
    const CandidateMatch m = search.refine(predicted, params);
    ASSERT_TRUE(m.found);
    EXPECT_LT(m.box.y0, 52);
  }
  params.use_reference = true;
  params.reference = {160.0, 48.0, 144.0};  // the yellow goal in a lamp's light
  {
    SCOPED_TRACE("yellow's reference: the yellow band");
    const CandidateMatch m = search.refine(predicted, params);
    ASSERT_TRUE(m.found);
    EXPECT_NEAR(m.box.y0, yellow.y0, 3);
  }
  params.reference = {160.0, 188.0, 108.0};  // a blue: neither band, nor the wall
  EXPECT_FALSE(search.refine(predicted, params).found);
}

TEST(CandidateSearch, AnObjectCutByTheImageSideLeavesTheWallBeyondItsEndOut) {
  // robots_block_yellow_goal: the goal's shaded side runs to 8 px from the
  // image's left edge, the room wall beyond; a dark-blue robot stands at its
  // right. The prediction is wider than the goal shows (pose error), and the
  // image's edge cuts the ring away there, which counts as contrasting: the
  // box slid over the wall's columns rather than the robot's, and 5 % of
  // yellow's samples were grey.
  hal::Frame f = wall(125);
  const planning::ImageBox goal{8, 30, 141, 130};
  paint(f, goal, 150, 62, 150);                // the side, shaded
  paint(f, {45, 30, 141, 130}, 183, 45, 154);  // the back, lit
  paint(f, {141, 40, 208, 130}, 36, 156, 118);
  CandidateSearch search;
  const vision::LabelImage labels = unlabelled();
  search.prepare(f.view(), labels);
  CandidateSearchParams face;
  face.open_ends = true;
  const planning::ImageBox predicted{22, 30, 161, 130};
  const CandidateMatch m = search.refine(predicted, face);
  ASSERT_TRUE(m.found);
  EXPECT_GE(m.box.x0, goal.x0) << "the wall's columns are in the box";
  EXPECT_LE(m.box.x1, goal.x1) << "the robot's columns are in the box";
  CandidateSearchParams untrimmed = face;
  untrimmed.trim_distance = 1e9;
  EXPECT_LT(search.refine(predicted, untrimmed).box.x0, goal.x0)
      << "the premise: untrimmed, the box reaches over the wall";
}

}  // namespace
}  // namespace autochroma::perception
