// What the fake systemctl leaves running in place of systemd for one unit: a
// supervisor process that starts the unit's ExecStart, gives it a
// NOTIFY_SOCKET (and WATCHDOG_USEC), marks it active on READY=1 as systemd
// does for Type=notify, kills it (SIGABRT) when the pings stop for
// WatchdogSec, stops it on SIGTERM (SIGTERM to its process group, SIGKILL
// after TimeoutStopSec) and records how it ended.
//
// Its state lives in files under ROOT/run/fake-systemd/UNIT/, so that each
// `systemctl` call (a new process, over ssh) can read it. The supervisor
// holds an flock on `lock` while it lives: the kernel drops it when the
// process dies however it dies, so "running" never rests on a pid that may
// have been reused or be a zombie nobody reaps.
#pragma once

#include <filesystem>
#include <string>

#include "fake_unit.hpp"

namespace autochroma::flash_test {

struct RuntimeFiles {
  RuntimeFiles(const std::filesystem::path& root, const std::string& unit);
  std::filesystem::path dir;
  std::filesystem::path state;           // activating|active|deactivating|inactive|failed
  std::filesystem::path result;          // how it last ended: "exit-code 1", "signal 15", ...
  std::filesystem::path lock;            // flock held by the living supervisor
  std::filesystem::path notify;          // the NOTIFY_SOCKET
  std::filesystem::path log;             // the service's stdout and stderr (its "journal")
  std::filesystem::path supervisor_pid;  // to signal it
  std::filesystem::path main_pid;        // the service's pid (its process group)
  std::filesystem::path enabled;         // exists once `enable`d
};

void writeFileAtomically(const std::filesystem::path& file, const std::string& text);
std::string readFileOr(const std::filesystem::path& file, const std::string& otherwise);

// The supervisor's body, run in a child of `systemctl start` that has
// already taken the lock (`lock_fd`). It writes one byte to `report_fd` when
// the start is decided ('R' ready, 'F' failed), then closes it, and exits
// when the service has ended.
[[noreturn]] void superviseService(const ServiceUnit& unit, const RuntimeFiles& files,
                                   int report_fd, int lock_fd);

}  // namespace autochroma::flash_test
