// gmock double of the Algorithm 1 machine's context.
#pragma once

#include <gmock/gmock.h>

#include "color_learning/color_learning_context.hpp"

namespace autochroma::testing {

class MockColorLearningContext : public color_learning::ColorLearningContext {
 public:
  MOCK_METHOD(void, chooseNextColor, (), (override));
  MOCK_METHOD(bool, colorChosen, (), (const, override));
  MOCK_METHOD(void, beginColor, (), (override));
  MOCK_METHOD(bool, colorTimeExceeded, (), (const, override));
  MOCK_METHOD(void, planTarget, (), (override));
  MOCK_METHOD(bool, targetRegionFound, (), (const, override));
  MOCK_METHOD(void, steer, (), (override));
  MOCK_METHOD(bool, atTargetPose, (), (const, override));
  MOCK_METHOD(void, startRotation, (), (override));
  MOCK_METHOD(bool, rotationExceeded, (), (const, override));
  MOCK_METHOD(void, stopMotion, (), (override));
  MOCK_METHOD(bool, poseUncertain, (), (const, override));
  MOCK_METHOD(void, beginRelocalising, (), (override));
  MOCK_METHOD(void, relocalise, (), (override));
  MOCK_METHOD(bool, poseFixed, (), (const, override));
  MOCK_METHOD(bool, relocalisationFailed, (), (const, override));
  MOCK_METHOD(void, collectSamples, (), (override));
  MOCK_METHOD(bool, enoughSamples, (), (const, override));
  MOCK_METHOD(bool, candidateLost, (), (const, override));
  MOCK_METHOD(bool, stationSampled, (), (const, override));
  MOCK_METHOD(void, nextStation, (), (override));
  MOCK_METHOD(bool, stationMissed, (), (const, override));
  MOCK_METHOD(void, runFitTest, (), (override));
  MOCK_METHOD(bool, gaussianFits, (), (const, override));
  MOCK_METHOD(void, learnGaussian, (), (override));
  MOCK_METHOD(void, learnHistogram, (), (override));
  MOCK_METHOD(void, updateColorMap, (), (override));
  MOCK_METHOD(bool, colorValid, (), (const, override));
  MOCK_METHOD(void, removeColorFromMap, (), (override));
  MOCK_METHOD(bool, refinable, (), (const, override));
  MOCK_METHOD(void, refine, (), (override));
  MOCK_METHOD(bool, refining, (), (const, override));
  MOCK_METHOD(void, revertRefinement, (), (override));
  MOCK_METHOD(void, nextColor, (), (override));
  MOCK_METHOD(void, writeResults, (), (override));
  MOCK_METHOD(bool, operateAfterLearning, (), (const, override));
  MOCK_METHOD(void, beginOperating, (), (override));
  MOCK_METHOD(void, planPatrol, (), (override));
  MOCK_METHOD(bool, atPatrolPoint, (), (const, override));
  MOCK_METHOD(void, nextPatrolPoint, (), (override));
  MOCK_METHOD(bool, mapNeedsRelearn, (), (const, override));
  MOCK_METHOD(void, beginRelearn, (), (override));
  MOCK_METHOD(bool, relearnPending, (), (const, override));
  MOCK_METHOD(bool, retryDue, (), (const, override));
  MOCK_METHOD(void, retryUnlearnt, (), (override));
};

}  // namespace autochroma::testing
