// Waiting for a descriptor in tests: poll() with a generous timeout, never a
// sleep, so a test is as fast as the kernel and fails instead of hanging.
#pragma once

#include <poll.h>

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace autochroma::hal::linux_links::test_support {

inline constexpr int kPollTimeoutMs = 5000;

// True when `fd` has any of `events` (or a hang-up or error) within the timeout.
inline bool waitFor(int fd, short events, int timeout_ms = kPollTimeoutMs) {
  pollfd entry{.fd = fd, .events = events, .revents = 0};
  return ::poll(&entry, 1, timeout_ms) > 0;
}

inline std::span<const uint8_t> bytesOf(std::string_view text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

inline std::string_view textOf(std::span<const uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace autochroma::hal::linux_links::test_support
