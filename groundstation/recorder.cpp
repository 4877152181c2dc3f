#include "groundstation/recorder.hpp"

namespace autochroma::groundstation {

base::Expected<std::unique_ptr<TlogRecorder>> TlogRecorder::open(const std::string& path,
                                                                 UnixNow now) {
  auto writer = link::TlogWriter::open(path);
  if (!writer) return base::Error{"--record: " + writer.error()};
  return std::unique_ptr<TlogRecorder>(new TlogRecorder(std::move(writer).value(), std::move(now)));
}

void TlogRecorder::onFrame(const link::FrameView& frame, int64_t /*received_us*/) {
  const int64_t t = now_();
  if (auto ok = writer_.append(static_cast<uint64_t>(t > 0 ? t : 0), frame.bytes()); !ok) {
    if (error_.empty()) error_ = ok.error();
    return;
  }
  ++records_;
}

}  // namespace autochroma::groundstation
