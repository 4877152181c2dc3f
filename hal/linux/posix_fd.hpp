// The POSIX plumbing the fd-based links share: an owning file descriptor and
// non-blocking read/write that turn "would block" into zero bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace autochroma::hal::linux_links {

// Owns one file descriptor and closes it once. Move-only.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd() { reset(); }
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  void reset(int fd = -1);

 private:
  int fd_ = -1;
};

// The outcome of one non-blocking transfer. `bytes` is zero when the call would
// have blocked; `error` is the errno of a real failure, 0 otherwise.
struct IoResult {
  size_t bytes = 0;
  int error = 0;
  bool end_of_file = false;  // read() returned 0: no more data will ever come
};

// One ::read / ::write, retried only on EINTR. EAGAIN is not an error.
IoResult readSome(int fd, std::span<uint8_t> buffer);
IoResult writeSome(int fd, std::span<const uint8_t> bytes);

// Sets O_NONBLOCK (and keeps the other flags); returns errno, or 0.
int setNonBlocking(int fd);

// `what path: strerror(error)`, the form every error here takes.
std::string osErrorMessage(const std::string& what, const std::string& path, int error);

}  // namespace autochroma::hal::linux_links
