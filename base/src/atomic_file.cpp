#include "base/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace autochroma::base {
namespace {

Error osError(const std::string& what, const std::string& path) {
  return Error{what + " " + path + ": " + std::strerror(errno)};
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

bool writeAll(int fd, std::span<const uint8_t> bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes) {
  std::string temp = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return osError("cannot create temporary file for", path);

  auto fail = [&](const std::string& what) {
    Error error = osError(what, temp);
    ::close(fd);
    ::unlink(temp.c_str());
    return error;
  };
  if (!writeAll(fd, bytes)) return fail("cannot write");
  if (::fsync(fd) != 0) return fail("cannot fsync");
  // mkstemp creates mode 0600; a map is not a secret, so use the usual 0644.
  if (::fchmod(fd, 0644) != 0) return fail("cannot chmod");
  if (::close(fd) != 0) {
    Error error = osError("cannot close", temp);
    ::unlink(temp.c_str());
    return error;
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    Error error = osError("cannot rename temporary file onto", path);
    ::unlink(temp.c_str());
    return error;
  }
  const int dir = ::open(directoryOf(path).c_str(), O_RDONLY | O_DIRECTORY);
  if (dir >= 0) {
    ::fsync(dir);  // Best effort: some filesystems refuse fsync on directories.
    ::close(dir);
  }
  return Ok{};
}

Expected<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return osError("cannot open", path);
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) return osError("cannot read", path);
  return content.str();
}

}  // namespace autochroma::base
