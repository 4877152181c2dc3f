// MAVLink v2 message signing (https://mavlink.io/en/guide/message_signing.html).
//
// A signed frame has incompat flag 0x01 and 13 more bytes after the CRC:
//   link_id (1) | timestamp (6, little-endian, 10 us units since 2015-01-01 UTC)
//   | first 6 bytes of SHA-256(secret_key (32) + header (10, STX included)
//                               + payload + CRC (2) + link_id + timestamp)
//
// Time is injected: Signer takes a function returning microseconds since the
// Unix epoch, so tests move time by hand. systemClockUnixUs is only the default.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include "base/expected.hpp"
#include "link/frame.hpp"
#include "link/sha256.hpp"

namespace autochroma::link {

using SecretKey = std::array<uint8_t, 32>;

inline constexpr int64_t kSigningEpochUnixS = 1420070400;  // 2015-01-01 00:00:00 UTC
// The specification's replay window: one minute, in 10 us units.
inline constexpr uint64_t kDefaultStaleWindow10us = 6'000'000;
inline constexpr uint64_t kMaxSigningTimestamp = (uint64_t{1} << 48) - 1;

using UnixClockUs = std::function<int64_t()>;
int64_t systemClockUnixUs();

// 10 us units since 2015-01-01 UTC (0 for earlier times).
uint64_t signingTimestampFromUnixUs(int64_t unix_us);

// A raw 32-byte key file (the format MAVProxy's and our --key-file read).
base::Expected<SecretKey> loadKeyFile(const std::string& path);
// The key MAVLink tools derive from a passphrase: SHA-256 of its bytes.
SecretKey keyFromPassphrase(std::string_view passphrase);

class Signer {
 public:
  Signer(const SecretKey& key, uint8_t link_id, UnixClockUs clock = systemClockUnixUs);

  // `buffer` holds a frame of `frame_len` bytes, encoded with kIncompatSigned set,
  // and has room for 13 more. Appends the signature; returns the new length.
  size_t sign(std::span<uint8_t> buffer, size_t frame_len);

  uint8_t linkId() const { return link_id_; }
  uint64_t lastTimestamp() const { return last_timestamp_; }
  // Resume after a restart from a stored timestamp; the next one is above it
  // even if the clock is behind (the specification asks for this).
  void restoreTimestamp(uint64_t stored) {
    if (stored > last_timestamp_) last_timestamp_ = stored;
  }

 private:
  SecretKey key_;
  uint8_t link_id_;
  UnixClockUs clock_;
  uint64_t last_timestamp_ = 0;
  Sha256 sha_;
};

enum class VerifyResult { kAccepted, kUnsigned, kBadSignature, kReplayed, kStale };
const char* toString(VerifyResult result);

struct VerifierStats {
  uint64_t accepted = 0;
  uint64_t bad_signature = 0;  // wrong key or altered bytes
  uint64_t replayed = 0;       // timestamp not above the last one of its stream
  uint64_t stale = 0;          // older than the newest seen by more than the window
};

class Verifier {
 public:
  // A stream is (sysid, compid, link_id). `stale_window_10us` is how far behind
  // the newest timestamp seen on any stream a frame may be.
  explicit Verifier(const SecretKey& key, uint64_t stale_window_10us = kDefaultStaleWindow10us);

  // Checks a complete, CRC-valid frame. Only an accepted frame updates the
  // replay state, so forged frames cannot grow or poison it.
  VerifyResult verify(const FrameView& frame);

  const VerifierStats& stats() const { return stats_; }
  uint64_t newestTimestamp() const { return newest_; }

 private:
  SecretKey key_;
  uint64_t stale_window_;
  Sha256 sha_;
  std::unordered_map<uint32_t, uint64_t> last_by_stream_;
  uint64_t newest_ = 0;
  VerifierStats stats_;
};

}  // namespace autochroma::link
