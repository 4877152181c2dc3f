#include "groundstation/source.hpp"

#include <chrono>

namespace autochroma::groundstation {

int64_t SteadyClock::nowUs() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace autochroma::groundstation
