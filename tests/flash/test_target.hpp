// The "robot" of the flash test: a root directory made for the test, with
// an empty dpkg database, and the shims that make commands run over ssh act
// on it: `dpkg` (--root=ROOT --force-not-root --force-script-chrootless),
// `dpkg-query` (--admindir), a `sudo` that logs and execs, and `systemctl`,
// the fake one (fake_systemctl.cpp). Nothing outside ROOT is written.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace autochroma::flash_test {

class TestTarget {
 public:
  // Makes `dir`/root and `dir`/shims; `fake_systemctl` is the helper binary.
  TestTarget(const std::filesystem::path& dir, const std::filesystem::path& fake_systemctl);
  ~TestTarget();  // stops the service (what the test started, it stops)

  const std::filesystem::path& root() const { return root_; }
  const std::filesystem::path& shimDir() const { return shims_; }
  // A path on the robot, in the root: inRoot("/etc/autochroma") -> ROOT/etc/autochroma.
  std::filesystem::path inRoot(const std::string& absolute) const;

  // dpkg-query's version of the installed package, or "" when it is not.
  std::string installedVersion(const std::string& package = "autochroma") const;
  // The fake systemd's state of the unit ("active", "failed", ...).
  std::string unitState(const std::string& unit = "autochroma") const;
  // The service's pid while it runs (its supervisor's record), or "".
  std::string mainPid(const std::string& unit = "autochroma") const;
  // The service's log (stdout and stderr of every start).
  std::string serviceLog(const std::string& unit = "autochroma") const;
  // Every `sudo` the robot ran, one command a line.
  std::string sudoLog() const;
  void stopService(const std::string& unit = "autochroma") const;

  // Every regular file under the root but the ones a running service
  // changes by itself (its state and --out, the fake journal and
  // watchdog counters), with its contents: to see that nothing changed.
  std::map<std::string, std::string> snapshot() const;

 private:
  std::filesystem::path root_;
  std::filesystem::path shims_;
  std::filesystem::path fake_systemctl_;
};

}  // namespace autochroma::flash_test
