// Small things every part of the flash test needs: a file's bytes, and a
// loopback port nobody listens on now.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace autochroma::flash_test {

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A free port on 127.0.0.1 for `socket_type` (SOCK_STREAM for sshd,
// SOCK_DGRAM for the telemetry): whoever binds it next may race another
// process, so callers retry a clash.
inline int freeLoopbackPort(int socket_type) {
  const int fd = ::socket(AF_INET, socket_type, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    port = ntohs(addr.sin_port);
  }
  ::close(fd);
  return port;
}

}  // namespace autochroma::flash_test
