#include "linux/pty_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <utility>

#include "linux/termios_config.hpp"

namespace autochroma::hal::linux_links {
namespace {

base::Error ptyError(const std::string& what, const std::string& path, int error) {
  return base::Error{osErrorMessage(what, path, error)};
}

}  // namespace

PtyLink::PtyLink(UniqueFd fd, std::string path, bool is_master)
    : fd_(std::move(fd)), path_(std::move(path)), is_master_(is_master) {}

base::Expected<std::unique_ptr<PtyLink>> PtyLink::openPair() {
  const std::string ptmx = "/dev/ptmx";
  UniqueFd master(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!master.valid()) return ptyError("cannot open pty master", ptmx, errno);
  if (::grantpt(master.get()) != 0) return ptyError("grantpt failed on", ptmx, errno);
  if (::unlockpt(master.get()) != 0) return ptyError("unlockpt failed on", ptmx, errno);
  std::array<char, 128> name{};
  if (const int error = ::ptsname_r(master.get(), name.data(), name.size()); error != 0) {
    return ptyError("ptsname failed on", ptmx, error);
  }
  std::string slave_path(name.data());
  // termios calls on a master act on the slave's settings, so the peer gets a
  // raw line even if it never configures the port itself. The speed is
  // nominal: a pty moves bytes as fast as both sides read.
  if (const int error = configureRaw8N1(master.get(), B115200); error != 0) {
    return ptyError("cannot set raw mode on pty", slave_path, error);
  }
  if (const int error = setNonBlocking(master.get()); error != 0) {
    return ptyError("cannot make non-blocking: pty", slave_path, error);
  }
  return std::unique_ptr<PtyLink>(new PtyLink(std::move(master), std::move(slave_path), true));
}

base::Expected<std::unique_ptr<PtyLink>> PtyLink::openPath(const std::string& path, int baud) {
  const auto speed = termiosSpeed(baud);
  if (!speed) {
    return base::Error{"tty " + path + ": baud " + std::to_string(baud) +
                       " has no termios speed (use a standard rate such as 57600 or 921600)"};
  }
  UniqueFd fd(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd.valid()) return ptyError("cannot open tty", path, errno);
  if (::isatty(fd.get()) == 0) return base::Error{"tty " + path + ": not a terminal"};
  if (const int error = configureRaw8N1(fd.get(), *speed); error != 0) {
    return ptyError("cannot configure tty", path, error);
  }
  return std::unique_ptr<PtyLink>(new PtyLink(std::move(fd), path, false));
}

bool PtyLink::slaveHungUp() const {
  pollfd entry{.fd = fd_.get(), .events = POLLOUT, .revents = 0};
  if (::poll(&entry, 1, 0) < 0) return false;
  return (entry.revents & POLLHUP) != 0;
}

void PtyLink::noteError(const char* what, int error) {
  last_error_ = osErrorMessage(what, path_, error);
}

size_t PtyLink::write(std::span<const uint8_t> bytes) {
  if (!fd_.valid() || bytes.empty()) return 0;
  if (is_master_) {
    // With no slave open the kernel would still queue the bytes and hand them
    // to whoever opens the slave next, long after they mattered.
    if (slaveHungUp()) return 0;
  } else if (peer_gone_) {
    return 0;
  }
  const IoResult result = writeSome(fd_.get(), bytes);
  if (result.error != 0) {
    noteError("cannot write to pty", result.error);
    // On a slave EIO means the master has gone; the fd will never work again.
    if (!is_master_) peer_gone_ = true;
  }
  return result.bytes;
}

size_t PtyLink::read(std::span<uint8_t> buffer) {
  if (!fd_.valid() || buffer.empty()) return 0;
  if (!is_master_ && peer_gone_) return 0;
  const IoResult result = readSome(fd_.get(), buffer);
  if (result.error == EIO && is_master_) {
    // The slave closed and everything it wrote has been read.
    peer_gone_ = true;
    return 0;
  }
  if (result.error != 0) {
    noteError("cannot read from pty", result.error);
    peer_gone_ = true;
    return 0;
  }
  if (result.end_of_file) {
    // VMIN=1 makes an empty non-blocking read EAGAIN, so 0 means hung up.
    peer_gone_ = true;
    return 0;
  }
  // EAGAIN on a master means a slave is open (a closed one gives EIO).
  if (is_master_ && result.bytes == 0) peer_gone_ = false;
  return result.bytes;
}

bool PtyLink::isOpen() const {
  if (!fd_.valid()) return false;
  if (!peer_gone_) return true;
  // A master recovers as soon as a peer has opened the slave again.
  return is_master_ && !slaveHungUp();
}

}  // namespace autochroma::hal::linux_links
