#include "link/signing.hpp"

#include <openssl/crypto.h>

#include <cassert>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "link/byte_order.hpp"

namespace autochroma::link {
namespace {

// The 48-bit signature over a frame's bytes up to and including link_id and
// timestamp: `signed_part` is the frame without its last 6 bytes.
std::array<uint8_t, 6> signature48(Sha256& sha, const SecretKey& key,
                                   std::span<const uint8_t> signed_part) {
  const Sha256Digest digest = sha.digest({key, signed_part});
  std::array<uint8_t, 6> out{};
  std::memcpy(out.data(), digest.data(), out.size());
  return out;
}

}  // namespace

int64_t systemClockUnixUs() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

uint64_t signingTimestampFromUnixUs(int64_t unix_us) {
  const int64_t since_2015_us = unix_us - kSigningEpochUnixS * 1'000'000;
  return since_2015_us <= 0 ? 0 : static_cast<uint64_t>(since_2015_us / 10);
}

base::Expected<SecretKey> loadKeyFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    return base::Error{path + ": cannot open key file: " + std::strerror(errno)};
  }
  SecretKey key{};
  // One byte more than a key, to tell "too long" from "exactly 32".
  std::array<uint8_t, 33> buf{};
  const size_t n = std::fread(buf.data(), 1, buf.size(), f);
  const bool read_error = std::ferror(f) != 0;
  std::fclose(f);
  if (read_error) return base::Error{path + ": cannot read key file"};
  if (n != key.size()) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const std::string have = ec ? std::to_string(n) + "+" : std::to_string(size);
    return base::Error{path + ": key file has " + have + " bytes, expected exactly 32"};
  }
  std::memcpy(key.data(), buf.data(), key.size());
  return key;
}

SecretKey keyFromPassphrase(std::string_view passphrase) {
  Sha256 sha;
  const auto* bytes = reinterpret_cast<const uint8_t*>(passphrase.data());
  return sha.digest({std::span<const uint8_t>(bytes, passphrase.size())});
}

Signer::Signer(const SecretKey& key, uint8_t link_id, UnixClockUs clock)
    : key_(key), link_id_(link_id), clock_(std::move(clock)) {}

size_t Signer::sign(std::span<uint8_t> buffer, size_t frame_len) {
  assert(frame_len >= kHeaderLen + kChecksumLen);
  assert(buffer.size() >= frame_len + kSignatureLen);
  assert(buffer[2] & kIncompatSigned);
  // Strictly increasing even when the clock stalls or steps back, or a receiver
  // would take the next frame for a replay.
  uint64_t ts = signingTimestampFromUnixUs(clock_());
  if (ts <= last_timestamp_) ts = last_timestamp_ + 1;
  if (ts > kMaxSigningTimestamp) ts = kMaxSigningTimestamp;
  last_timestamp_ = ts;

  uint8_t* sig = buffer.data() + frame_len;
  sig[0] = link_id_;
  wire::putU48(sig, 1, ts);
  const auto mac = signature48(sha_, key_, buffer.first(frame_len + 7));
  std::memcpy(sig + 7, mac.data(), mac.size());
  return frame_len + kSignatureLen;
}

const char* toString(VerifyResult result) {
  switch (result) {
    case VerifyResult::kAccepted:
      return "accepted";
    case VerifyResult::kUnsigned:
      return "unsigned";
    case VerifyResult::kBadSignature:
      return "bad signature";
    case VerifyResult::kReplayed:
      return "replayed timestamp";
    case VerifyResult::kStale:
      return "stale timestamp";
  }
  return "?";
}

Verifier::Verifier(const SecretKey& key, uint64_t stale_window_10us)
    : key_(key), stale_window_(stale_window_10us) {}

VerifyResult Verifier::verify(const FrameView& frame) {
  if (!frame.isSigned()) return VerifyResult::kUnsigned;
  const std::span<const uint8_t> bytes = frame.bytes();
  const std::span<const uint8_t> sig = frame.signature();
  const auto mac = signature48(sha_, key_, bytes.first(bytes.size() - 6));
  // Constant time, so response timing does not reveal how many tag bytes match.
  if (CRYPTO_memcmp(mac.data(), sig.data() + 7, mac.size()) != 0) {
    ++stats_.bad_signature;
    return VerifyResult::kBadSignature;
  }
  const uint64_t ts = wire::getU48(sig.data(), 1);
  const uint32_t stream = (static_cast<uint32_t>(frame.sysid()) << 16) |
                          (static_cast<uint32_t>(frame.compid()) << 8) | sig[0];
  auto it = last_by_stream_.find(stream);
  if (it != last_by_stream_.end() && ts <= it->second) {
    ++stats_.replayed;
    return VerifyResult::kReplayed;
  }
  if (ts + stale_window_ < newest_) {
    ++stats_.stale;
    return VerifyResult::kStale;
  }
  if (it == last_by_stream_.end()) {
    last_by_stream_.emplace(stream, ts);
  } else {
    it->second = ts;
  }
  if (ts > newest_) newest_ = ts;
  ++stats_.accepted;
  return VerifyResult::kAccepted;
}

}  // namespace autochroma::link
