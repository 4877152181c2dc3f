// Where telemetry comes from: a live byte link (UDP, serial, pty), or a .tlog
// replayed on its own timestamps. Each source also says what time it is: the
// clock the vehicle state is judged by (a live link's monotonic time, or the
// replay's position in the log), so lost-link and rates mean the same in both.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "groundstation/decoder.hpp"
#include "groundstation/frame_out.hpp"
#include "hal/byte_link.hpp"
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
  // Hands what has arrived to the decoder; returns the bytes (or frames) fed.
  virtual size_t pump(TelemetryDecoder& decoder) = 0;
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

class LiveSource final : public Source {
 public:
  // `clock` must outlive the source.
  LiveSource(std::unique_ptr<hal::ByteLink> link, std::string description, const hal::Clock& clock);

  size_t pump(TelemetryDecoder& decoder) override;
  int64_t nowUs() const override { return clock_.nowUs(); }
  int64_t unixUs() const override;
  FrameOut& out() override { return out_; }
  bool finished() const override { return false; }
  int pollFd() const override;
  std::string describe() const override { return description_; }
  hal::ByteLink& link() { return *link_; }
  // What a peer needs to find us: the listening UDP port, the pty's slave path.
  std::optional<uint16_t> udpPort() const;
  std::optional<std::string> ptyPath() const;

 private:
  std::unique_ptr<hal::ByteLink> link_;
  std::string description_;
  const hal::Clock& clock_;
  LinkFrameOut out_;
  std::vector<uint8_t> buffer_;
};

// Opens `url` (the forms of hal/linux openByteLink). A new pty pair's slave
// path and a UDP listener's port go into the description.
base::Expected<std::unique_ptr<LiveSource>> openLiveSource(const std::string& url,
                                                           const hal::Clock& clock);

}  // namespace autochroma::groundstation
