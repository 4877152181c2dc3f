// --record FILE.tlog: every frame received (CRC-checked, so a tlog reader can
// walk it), stamped with the source's Unix time: the wall clock for a live
// link, the log's own time for a replay.
#pragma once

#include <functional>
#include <string>

#include "groundstation/decoder.hpp"
#include "link/tlog.hpp"

namespace autochroma::groundstation {

class TlogRecorder final : public DecodeListener {
 public:
  using UnixNow = std::function<int64_t()>;
  static base::Expected<std::unique_ptr<TlogRecorder>> open(const std::string& path, UnixNow now);

  void onFrame(const link::FrameView& frame, int64_t received_us) override;
  base::Status close() { return writer_.close(); }
  uint64_t records() const { return records_; }
  // The first write error, if any (recording goes on without it).
  const std::string& error() const { return error_; }

 private:
  TlogRecorder(link::TlogWriter writer, UnixNow now)
      : writer_(std::move(writer)), now_(std::move(now)) {}
  link::TlogWriter writer_;
  UnixNow now_;
  uint64_t records_ = 0;
  std::string error_;
};

}  // namespace autochroma::groundstation
