#include "state/state_write.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <string_view>

#include "base/atomic_file.hpp"

namespace autochroma::state {
namespace {

struct CrashPlan {
  enum class Kind { kNone, kTorn, kAfter } kind = Kind::kNone;
  long write = 0;  // the K-th write, from 1
};

CrashPlan planFromEnvironment() {
  const char* value = std::getenv(kCrashVariable);
  if (value == nullptr) return {};
  const std::string_view text(value);
  CrashPlan plan;
  std::string_view number;
  if (text.starts_with("torn:")) {
    plan.kind = CrashPlan::Kind::kTorn;
    number = text.substr(5);
  } else if (text.starts_with("after:")) {
    plan.kind = CrashPlan::Kind::kAfter;
    number = text.substr(6);
  } else {
    return {};
  }
  const std::string digits(number);
  char* end = nullptr;
  plan.write = std::strtol(digits.c_str(), &end, 10);
  if (digits.empty() || *end != '\0' || plan.write < 1) return {};
  return plan;
}

// Leaves what a kill in the middle of writeFileAtomically leaves: a
// temporary file beside `path` with the first part of `bytes`, and no rename.
[[noreturn]] void dieTearing(const std::string& path, std::span<const uint8_t> bytes) {
  std::string temp = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd >= 0) {
    // Cut at a point that moves with the size, never the whole file.
    const size_t cut = bytes.empty() ? 0 : (bytes.size() * 37 / 100) % bytes.size();
    size_t done = 0;
    while (done < cut) {
      const ssize_t n = ::write(fd, bytes.data() + done, cut - done);
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    ::fsync(fd);
  }
  ::raise(SIGKILL);
  std::abort();  // not reached: SIGKILL cannot be caught
}

}  // namespace

base::Status writeStateFile(const std::string& path, std::span<const uint8_t> bytes) {
  static const CrashPlan plan = planFromEnvironment();
  static long writes = 0;
  ++writes;
  if (plan.kind == CrashPlan::Kind::kTorn && writes == plan.write) dieTearing(path, bytes);
  base::Status written = base::writeFileAtomically(path, bytes);
  if (plan.kind == CrashPlan::Kind::kAfter && writes == plan.write && written) {
    ::raise(SIGKILL);
    std::abort();
  }
  return written;
}

}  // namespace autochroma::state
