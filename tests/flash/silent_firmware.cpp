// A broken firmware for the flash test: it starts, tells the service manager
// READY=1 and keeps the watchdog fed, so the unit is active, but it sends no
// telemetry. Only the health check's HEARTBEAT can tell it from a good one.
// It stops on SIGTERM, as the firmware does.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

void notify(const char* message) {
  const char* path = std::getenv("NOTIFY_SOCKET");
  if (path == nullptr || std::strlen(path) >= sizeof(sockaddr_un::sun_path)) return;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strcpy(addr.sun_path, path);
  if (addr.sun_path[0] == '@') addr.sun_path[0] = '\0';  // the abstract namespace
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  sendto(fd, message, std::strlen(message), 0, reinterpret_cast<const sockaddr*>(&addr),
         sizeof addr);
  close(fd);
}

}  // namespace

int main() {
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGINT);
  sigprocmask(SIG_BLOCK, &stop, nullptr);
  std::printf("silent firmware: ready, and no telemetry\n");
  std::fflush(stdout);
  notify("READY=1");
  const char* usec = std::getenv("WATCHDOG_USEC");
  const long long period_us = usec != nullptr ? std::atoll(usec) / 2 : 1000000;
  const timespec wait{period_us / 1000000, (period_us % 1000000) * 1000};
  for (;;) {
    const int signo = sigtimedwait(&stop, nullptr, &wait);
    if (signo == SIGTERM || signo == SIGINT) return 0;
    notify("WATCHDOG=1");
  }
}
