// The part of a systemd service unit that the flash test's fake systemctl
// acts on, read from a root made for the test: ExecStart with its absolute
// paths moved into that root (so /usr/bin/autochroma runs
// ROOT/usr/bin/autochroma on ROOT/etc/autochroma/...), the working and state
// directories, Environment=, and the start, stop and watchdog timeouts.
// Everything else in the file (User=, hardening, [Install]) is not
// emulated: the test is about installing and restarting, not sandboxing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace autochroma::flash_test {

struct ServiceUnit {
  std::string name;                               // "autochroma", without ".service"
  std::filesystem::path file;                     // where it was read from
  std::vector<std::string> argv;                  // ExecStart, mapped into the root
  std::filesystem::path working_dir;              // mapped; empty: the root itself
  std::vector<std::string> environment;           // NAME=VALUE
  std::vector<std::filesystem::path> state_dirs;  // StateDirectory=, mapped
  std::string type = "simple";                    // Type=
  double start_timeout_s = 90;                    // TimeoutStartSec= (systemd's default)
  double stop_timeout_s = 90;                     // TimeoutStopSec=
  double watchdog_s = 0;                          // WatchdogSec=; 0: none
};

// "/usr/bin/x" -> ROOT/usr/bin/x, "--opt=/etc/y" -> "--opt=ROOT/etc/y";
// other words as they are.
std::string mapIntoRoot(const std::filesystem::path& root, const std::string& word);

// Splits an ExecStart= or Environment= value into words as systemd does
// (whitespace, "double" and 'single' quotes, backslash escapes).
std::vector<std::string> splitUnitWords(const std::string& value);

// Seconds from a systemd time span ("10", "10s", "500ms", "1min 30s");
// "infinity" and "0" give 0 (no timeout). Nothing when it does not parse.
std::optional<double> parseTimeSpan(const std::string& value);

// The unit `name` (with or without ".service") from ROOT/etc/systemd/system,
// ROOT/lib/systemd/system or ROOT/usr/lib/systemd/system; an error message
// naming the file and line when it cannot be read or has no ExecStart.
struct UnitOrError {
  std::optional<ServiceUnit> unit;
  std::string error;
};
UnitOrError loadServiceUnit(const std::filesystem::path& root, const std::string& name);

}  // namespace autochroma::flash_test
