// A ByteLink over a POSIX pseudo-terminal or any tty opened by path, through
// termios directly. libserialport 0.1.1 refuses ptys (sp_get_port_by_name
// fails for /dev/pts/N: it looks the device up in /sys/class/tty, and ptys
// are not there), so tests, the simulator and virtual links come through here.
//
// Two ways in:
//  - openPair() makes a new pty and keeps its master side. slavePath() is the
//    /dev/pts/N a peer process (or openPath()) opens, as if it were a serial
//    port. Bytes written before any slave has opened wait in the kernel for it.
//  - openPath() opens an existing tty or pty slave by name, raw 8N1 at a baud
//    rate (which a pty accepts and ignores).
//
// Disconnects. The master cannot stop a peer closing the slave. When the last
// slave descriptor closes, read() on the master first returns everything the
// slave wrote before closing (the kernel flushes it), then the master reports
// EIO: from then isOpen() is false, read() returns 0, and write() refuses
// (returns 0) rather than queueing bytes for a future reader. When a peer
// opens the slave again, isOpen() turns true and both directions work again
// with the same PtyLink. A link opened by path cannot recover: once the master
// side has gone (read() sees end of file, or write() sees EIO), it stays closed
// and the caller opens a new one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "linux/posix_fd.hpp"

namespace autochroma::hal::linux_links {

class PtyLink final : public hal::ByteLink {
 public:
  // A new pty pair; this link is its master, raw 8N1 and non-blocking.
  static base::Expected<std::unique_ptr<PtyLink>> openPair();
  // An existing tty or pty (the slave of someone else's pair) by path.
  static base::Expected<std::unique_ptr<PtyLink>> openPath(const std::string& path, int baud);

  size_t write(std::span<const uint8_t> bytes) override;
  size_t read(std::span<uint8_t> buffer) override;
  bool isOpen() const override;

  // The slave's path for a pair (what a peer opens); the path itself when
  // opened by path.
  const std::string& slavePath() const { return path_; }
  bool isMaster() const { return is_master_; }
  // The descriptor, for poll(); owned by the link.
  int fd() const { return fd_.get(); }
  // The last OS error seen by read() or write(), naming the path; empty if none.
  const std::string& lastError() const { return last_error_; }

 private:
  PtyLink(UniqueFd fd, std::string path, bool is_master);
  // For a master: whether no slave descriptor is open now (POLLHUP).
  bool slaveHungUp() const;
  void noteError(const char* what, int error);

  UniqueFd fd_;
  std::string path_;
  bool is_master_;
  // Master: a read() saw EIO, so the slave closed; cleared when it is back.
  // Path: the other side hung up, for good.
  bool peer_gone_ = false;
  std::string last_error_;
};

}  // namespace autochroma::hal::linux_links
