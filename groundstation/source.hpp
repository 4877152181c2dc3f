// Where telemetry comes from when it is not live (links.hpp): a .tlog
// replayed on its own timestamps. A source also says what time it is: the
// clock the vehicle state is judged by (the replay's position in the log), so
// lost-link and rates mean the same as on a live link's monotonic time.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "groundstation/decoder.hpp"
#include "groundstation/frame_out.hpp"
#include "hal/clock.hpp"
#include "link/tlog.hpp"

namespace autochroma::groundstation {

// hal::Clock over std::chrono::steady_clock, for the live console.
class SteadyClock final : public hal::Clock {
 public:
  int64_t nowUs() const override;
};

class Source {
 public:
  virtual ~Source() = default;
  // Hands what has arrived to the sink; returns the bytes (or frames) fed.
  virtual size_t pump(ByteSink& sink) = 0;
  // The time the decoder is told.
  virtual int64_t nowUs() const = 0;
  // Microseconds since the Unix epoch for a recording of what arrives now.
  virtual int64_t unixUs() const = 0;
  virtual FrameOut& out() = 0;
  // A replay at its end; a live link never finishes by itself.
  virtual bool finished() const = 0;
  // A descriptor to poll() for input, or -1 (then poll with a timeout).
  virtual int pollFd() const { return -1; }
  virtual std::string describe() const = 0;
};

}  // namespace autochroma::groundstation
