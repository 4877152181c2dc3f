// The firmware as a systemd service (Type=notify, WatchdogSec): READY=1 once
// the HAL is open and the state loaded, WATCHDOG=1 from the control loop, a
// STATUS= line systemctl status shows, and STOPPING=1 on the way out.
//
// Started by anything else, NOTIFY_SOCKET is unset and every call is a no-op,
// so the same binary runs from a shell. The watchdog is pinged from the loop
// and nowhere else: a loop stuck in a driver or a camera stops the pings, and
// systemd kills and restarts the service (Restart=on-failure) — which then
// resumes from the state directory.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace autochroma::app {

class ServiceNotifier {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  // Reads NOTIFY_SOCKET and WATCHDOG_USEC (and WATCHDOG_PID) from the
  // environment, as libsystemd does; `now` is injected for tests.
  explicit ServiceNotifier(Clock now = std::chrono::steady_clock::now);

  // Under a service manager (NOTIFY_SOCKET set).
  bool supervised() const { return supervised_; }
  // The manager's watchdog period (0: no watchdog).
  int64_t watchdogUs() const { return watchdog_us_; }

  void ready(const std::string& status);
  void status(const std::string& status);
  // Once per control cycle: sends WATCHDOG=1 when half the period has passed
  // since the last ping, so a 30 Hz loop is not 30 datagrams a second.
  void loopAlive();
  void stopping(const std::string& status);

  // Datagrams sent, for tests and the report (failures are not retried: the
  // manager may be gone, and the firmware must not stop for it).
  int64_t sent() const { return sent_; }
  int64_t failed() const { return failed_; }

 private:
  void send(const std::string& message);

  Clock now_;
  bool supervised_ = false;
  int64_t watchdog_us_ = 0;
  std::chrono::steady_clock::time_point last_ping_{};
  int64_t sent_ = 0;
  int64_t failed_ = 0;
};

}  // namespace autochroma::app
