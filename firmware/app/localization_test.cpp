#include "app/localization_test.hpp"

namespace autochroma::app {

// Replaced once perception lands (issue 4): not a result.
LocalizationSummary localizationTest(const world::World& /*world*/, const vision::ColorMap& /*map*/,
                                     const hal::Pose2D& /*start*/, const hal::Pose2D& /*believed*/,
                                     uint64_t /*seed*/) {
  return {};
}

}  // namespace autochroma::app
