// The ledger of Algorithm 1's colours: the models held once, the map built
// from them only at UpdateColorMap and RemoveFromMap, and what a colour's
// record says after learning, validation, refinement and a relearn.
#include "learning/color_ledger.hpp"

#include <gtest/gtest.h>

#include <variant>
#include <vector>

#include "learning/color_learner.hpp"

namespace autochroma::learning {
namespace {

using vision::Color3;

constexpr Color3 kBlueish{{90, 170, 100}};
constexpr Color3 kReddish{{80, 100, 190}};

std::vector<Color3> samplesAround(Color3 c, int n) {
  std::vector<Color3> out;
  for (int i = 0; i < n; ++i) {
    Color3 s = c;
    s[0] = static_cast<uint8_t>(c[0] + (i % 5) - 2);
    s[1] = static_cast<uint8_t>(c[1] + (i % 3) - 1);
    out.push_back(s);
  }
  return out;
}

class ColorLedgerTest : public ::testing::Test {
 protected:
  vision::ColorMap map{vision::Quantizer{}, {"blue", "red"}};
  ColorLedger ledger{2, map, vision::ColorMapParams{}};
  ColorLearnerParams learner;
  std::vector<Color3> blue = samplesAround(kBlueish, 200);
  std::vector<Color3> red = samplesAround(kReddish, 200);
};

TEST_F(ColorLedgerTest, StartsWithEveryColourToAttemptAndNothingKnown) {
  ASSERT_EQ(ledger.size(), 2u);
  for (int c = 0; c < 2; ++c) {
    EXPECT_TRUE(ledger.pending()[static_cast<size_t>(c)]);
    EXPECT_FALSE(ledger.isKnown(c));
    EXPECT_FALSE(vision::isLearnt(ledger.model(c)));
    EXPECT_EQ(ledger.record(c).attempts, 0);
    EXPECT_EQ(ledger.record(c).p_value, -1.0);
  }
  EXPECT_EQ(&ledger.map(), &map);
}

TEST_F(ColorLedgerTest, ALearntModelReachesTheMapOnlyWhenPublished) {
  ledger.learnt(0, learnGaussParams(blue), blue, 0.4);
  EXPECT_TRUE(vision::isLearnt(ledger.models()[0]));
  EXPECT_EQ(ledger.record(0).attempts, 1);
  EXPECT_EQ(ledger.record(0).samples, blue.size());
  EXPECT_EQ(ledger.record(0).p_value, 0.4);
  EXPECT_NEAR(ledger.learntMean(0)[1], kBlueish[1], 1.0);
  EXPECT_EQ(map.lookup(kBlueish), vision::kUnlabeled) << "UpdateColorMap has not run";
  ledger.publish();
  EXPECT_EQ(map.lookup(kBlueish), 0);
}

TEST_F(ColorLedgerTest, ForgettingOneColourKeepsTheMapOfTheOthers) {
  ledger.learnt(0, learnGaussParams(blue), blue, 0.4);
  ledger.learnt(1, learnGaussParams(red), red, 0.3);
  ledger.publish();
  ASSERT_EQ(map.lookup(kReddish), 1);
  ledger.forget(0);
  EXPECT_FALSE(vision::isLearnt(ledger.model(0)));
  EXPECT_EQ(map.lookup(kBlueish), vision::kUnlabeled);
  EXPECT_EQ(map.lookup(kReddish), 1);
}

TEST_F(ColorLedgerTest, ForgettingLeavesAModelNotYetPublishedOutOfTheMap) {
  // An operator relearns blue in the frame between red's learning and
  // UpdateColorMap: the map drops blue, and red waits for its UpdateColorMap.
  ledger.learnt(0, learnGaussParams(blue), blue, 0.4);
  ledger.publish();
  ledger.learnt(1, learnGaussParams(red), red, 0.3);
  ledger.reopen(0);
  EXPECT_EQ(map.lookup(kBlueish), vision::kUnlabeled);
  EXPECT_EQ(map.lookup(kReddish), vision::kUnlabeled);
  EXPECT_TRUE(ledger.pending()[0]);
  EXPECT_FALSE(ledger.isKnown(0));
  EXPECT_EQ(ledger.record(0).learnt_at_s, -1.0);
  ledger.publish();
  EXPECT_EQ(map.lookup(kReddish), 1);
}

TEST_F(ColorLedgerTest, OnlyAValidatedColourIsKnownWhenItsAttemptEnds) {
  ledger.learnt(0, learnGaussParams(blue), blue, 0.4);
  ledger.publish();
  ledger.close(0, /*valid=*/false, 12.0);
  EXPECT_FALSE(ledger.pending()[0]);
  EXPECT_FALSE(ledger.isKnown(0));
  EXPECT_FALSE(vision::isLearnt(ledger.model(0))) << "not trusted: forgotten";
  EXPECT_EQ(map.lookup(kBlueish), vision::kUnlabeled);

  ledger.learnt(1, learnGaussParams(red), red, 0.3);
  ledger.publish();
  ledger.close(1, /*valid=*/true, 15.0);
  EXPECT_TRUE(ledger.isKnown(1));
  EXPECT_EQ(ledger.record(1).learnt_at_s, 15.0);
  EXPECT_EQ(map.lookup(kReddish), 1);
  // Without a model, valid or not, nothing is known.
  ColorLedger empty{2, map, vision::ColorMapParams{}};
  empty.close(0, /*valid=*/true, 1.0);
  EXPECT_FALSE(empty.isKnown(0));
}

TEST_F(ColorLedgerTest, ARefinementUpdatesTheValidHistogramAndRollsBack) {
  ledger.learnt(0, learnHistVals(blue, learner), blue, 0.01);
  ledger.publish();
  ledger.validate(0, 5.0);
  ledger.checkpoint(0);
  const auto total = [&] { return std::get<vision::HistogramModel>(ledger.model(0)).total(); };
  const uint64_t valid_total = total();
  const std::vector<Color3> more = samplesAround(Color3{{95, 165, 105}}, 50);
  ASSERT_TRUE(ledger.refined(0, more));
  EXPECT_EQ(total(), valid_total + more.size()) << "updated, not replaced";
  EXPECT_EQ(ledger.record(0).refinements, 1);
  EXPECT_EQ(ledger.record(0).samples, blue.size() + more.size());
  ledger.publish();
  ledger.closeRefined(0);  // Time[Color] ran out before Valid()
  EXPECT_TRUE(ledger.isKnown(0));
  EXPECT_FALSE(ledger.pending()[0]);
  EXPECT_EQ(total(), valid_total);
  EXPECT_EQ(ledger.record(0).refinements, 0);
  EXPECT_EQ(ledger.record(0).samples, blue.size());
  EXPECT_EQ(ledger.record(0).learnt_at_s, 5.0);
  // Rolling back twice, or another colour, changes nothing more.
  ledger.rollback(0);
  ledger.rollback(1);
  EXPECT_EQ(total(), valid_total);
}

TEST_F(ColorLedgerTest, OnlyAHistogramIsRefined) {
  ledger.learnt(0, learnGaussParams(blue), blue, 0.4);
  ledger.checkpoint(0);
  EXPECT_FALSE(ledger.refined(0, red));
  EXPECT_EQ(ledger.record(0).refinements, 0);
  EXPECT_TRUE(std::holds_alternative<vision::GaussianModel>(ledger.model(0)));
  EXPECT_FALSE(ledger.refined(1, red)) << "no checkpoint of that colour";
}

// A colour from a state directory: known and not to be attempted, its model
// and record as saved, in the map from the next publish() on.
TEST_F(ColorLedgerTest, ARestoredColourIsKnownWithItsModelAndRecord) {
  ColorRecord saved;
  saved.p_value = 0.25;
  saved.samples = 321;
  saved.attempts = 2;
  saved.refinements = 1;
  saved.learnt_at_s = 42.5;
  ledger.restore(RestoredColor{1, learnGaussParams(red), saved});
  EXPECT_TRUE(ledger.isKnown(1));
  EXPECT_FALSE(ledger.pending()[1]);
  EXPECT_EQ(ledger.record(1), saved);
  EXPECT_TRUE(std::holds_alternative<vision::GaussianModel>(ledger.model(1)));
  EXPECT_NEAR(ledger.learntMean(1)[2], kReddish[2], 1.0);
  EXPECT_FALSE(ledger.isKnown(0));
  EXPECT_TRUE(ledger.pending()[0]) << "the other colour is still to attempt";
  EXPECT_EQ(map.lookup(kReddish), vision::kUnlabeled) << "not published yet";
  ledger.publish();
  EXPECT_EQ(map.lookup(kReddish), 1);
  // An operator's relearn treats it like any known colour.
  ledger.reopen(1);
  EXPECT_FALSE(ledger.isKnown(1));
  EXPECT_TRUE(ledger.pending()[1]);
  EXPECT_EQ(map.lookup(kReddish), vision::kUnlabeled);
}

// What the state directory saves: a known colour's model as it last passed
// Valid(), never a refinement in progress, and nothing for an unknown colour.
TEST_F(ColorLedgerTest, TheValidatedModelIsTheCheckpointWhileARefinementIsUnderWay) {
  EXPECT_FALSE(ledger.validated(0));
  ledger.learnt(0, learnHistVals(blue, learner), blue, 0.01);
  EXPECT_FALSE(ledger.validated(0)) << "learnt, not yet valid";
  ledger.publish();
  ledger.validate(0, 5.0);
  ledger.checkpoint(0);
  const auto total = [](const vision::ColorModel& m) {
    return std::get<vision::HistogramModel>(m).total();
  };
  ASSERT_TRUE(ledger.validated(0));
  const uint64_t valid_total = total(ledger.validated(0)->model);
  EXPECT_EQ(ledger.validated(0)->record.learnt_at_s, 5.0);
  const std::vector<Color3> more = samplesAround(Color3{{95, 165, 105}}, 50);
  ASSERT_TRUE(ledger.refined(0, more));
  ASSERT_TRUE(ledger.validated(0));
  EXPECT_EQ(total(ledger.validated(0)->model), valid_total) << "the refinement is not valid yet";
  EXPECT_EQ(ledger.validated(0)->record.refinements, 0);
  // The refinement passes Valid() and the next one begins from it.
  ledger.checkpoint(0);
  EXPECT_EQ(total(ledger.validated(0)->model), valid_total + more.size());
  EXPECT_EQ(ledger.validated(0)->record.refinements, 1);
  ledger.reopen(0);
  EXPECT_FALSE(ledger.validated(0));
}

}  // namespace
}  // namespace autochroma::learning
