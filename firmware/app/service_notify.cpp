#include "app/service_notify.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>

namespace autochroma::app {

ServiceNotifier::ServiceNotifier(Clock now) : now_(std::move(now)) {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  supervised_ = socket != nullptr && socket[0] != '\0';
  uint64_t usec = 0;
  // > 0 only when WATCHDOG_USEC is set and WATCHDOG_PID, if set, is us.
  if (supervised_ && sd_watchdog_enabled(0, &usec) > 0) watchdog_us_ = static_cast<int64_t>(usec);
}

void ServiceNotifier::send(const std::string& message) {
  if (!supervised_) return;
  // sd_notify: > 0 sent, 0 no socket, < 0 -errno.
  if (sd_notify(0, message.c_str()) > 0) {
    ++sent_;
  } else {
    ++failed_;
  }
}

void ServiceNotifier::ready(const std::string& status) {
  send("READY=1\nSTATUS=" + status);
  last_ping_ = now_();
}

void ServiceNotifier::status(const std::string& status) {
  send("STATUS=" + status);
}

void ServiceNotifier::loopAlive() {
  if (watchdog_us_ <= 0) return;
  const auto now = now_();
  if (now - last_ping_ < std::chrono::microseconds(watchdog_us_ / 2)) return;
  last_ping_ = now;
  send("WATCHDOG=1");
}

void ServiceNotifier::stopping(const std::string& status) {
  send("STOPPING=1\nSTATUS=" + status);
}

}  // namespace autochroma::app
