// gmock double of the free-space machine's context.
#pragma once

#include <gmock/gmock.h>

#include "free_space/free_space_context.hpp"

namespace autochroma::testing {

class MockFreeSpaceContext : public free_space::FreeSpaceContext {
 public:
  MOCK_METHOD(void, startAttempt, (), (override));
  MOCK_METHOD(void, resumeCollecting, (), (override));
  MOCK_METHOD(void, drive, (), (override));
  MOCK_METHOD(void, collectFrame, (), (override));
  MOCK_METHOD(bool, enoughFrames, (), (const, override));
  MOCK_METHOD(bool, routeFinished, (), (const, override));
  MOCK_METHOD(void, stopMotion, (), (override));
  MOCK_METHOD(void, labelFrames, (), (override));
  MOCK_METHOD(bool, enoughLabelledPixels, (), (const, override));
  MOCK_METHOD(void, train, (), (override));
  MOCK_METHOD(void, validate, (), (override));
  MOCK_METHOD(bool, modelValid, (), (const, override));
  MOCK_METHOD(bool, attemptsLeft, (), (const, override));
  MOCK_METHOD(void, publish, (), (override));
  MOCK_METHOD(void, writeResults, (), (override));
};

}  // namespace autochroma::testing
