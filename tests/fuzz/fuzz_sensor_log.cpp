// Feeds arbitrary bytes to the sensor-log reader (hal/log). The sanitizers
// catch any out-of-bounds read or oversized allocation; on top of that every
// stop and error must be one line naming the source and a byte, and every
// record the reader hands out must encode back to a record that decodes to
// the same bytes. Chunk CRCs would stop a mutation at the first chunk, so the
// input is also read as the payload of one chunk with its CRC made right,
// which takes the fuzzer into the records and their bodies.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "base/crc32.hpp"
#include "log/byte_codec.hpp"
#include "log/log_format.hpp"
#include "log/log_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace hl = autochroma::hal_log;

void expectLine(const std::string& message) {
  if (message.rfind("<memory>: byte ", 0) != 0 || message.find('\n') != std::string::npos) {
    std::fprintf(stderr, "malformed error message: %s\n", message.c_str());
    std::abort();
  }
}

void readAll(std::span<const uint8_t> input) {
  auto reader = hl::LogReader::over(hl::memorySource(input), "<memory>");
  if (!reader.ok()) {
    expectLine(reader.error());
    return;
  }
  while (hl::Record* r = reader.value().next()) {
    std::vector<uint8_t> bytes;
    hl::encodeRecord(*r, bytes);
    hl::ByteReader head(bytes);
    const auto type = static_cast<hl::RecordType>(head.u8());
    const uint32_t length = head.u32();
    const int64_t t_us = head.i64();
    auto again = hl::decodeRecord(type, t_us, head.bytes(length));
    std::vector<uint8_t> twice;
    if (again.ok()) hl::encodeRecord(again.value(), twice);
    if (!again.ok() || twice != bytes) {
      std::fprintf(stderr, "round trip mismatch for a %s record\n", hl::typeName(type));
      std::abort();
    }
  }
  if (reader.value().stop().kind != hl::LogStop::Kind::kEnd)
    expectLine(reader.value().stopMessage());
}

std::vector<uint8_t> asOneChunk(std::span<const uint8_t> payload) {
  std::vector<uint8_t> out = hl::fileHeaderBytes();
  std::vector<uint8_t> head;
  hl::ByteWriter w(head);
  w.bytes({reinterpret_cast<const uint8_t*>(hl::kChunkMagic), 4});
  w.u32(static_cast<uint32_t>(payload.size()));
  w.u32(0);
  w.u64(0);
  w.u32(autochroma::base::crc32(payload, autochroma::base::crc32(head)));
  out.insert(out.end(), head.begin(), head.end());
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  readAll(input);
  if (size > 0 && size <= hl::kMaxChunkPayload) readAll(asOneChunk(input));
  return 0;
}
