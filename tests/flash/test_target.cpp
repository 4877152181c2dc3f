#include "test_target.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "run_command.hpp"
#include "test_support.hpp"

namespace autochroma::flash_test {
namespace fs = std::filesystem;

namespace {

std::string chomp(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
    s.pop_back();
  return s;
}

void writeShim(const fs::path& file, const std::string& body) {
  std::ofstream(file) << "#!/bin/sh\n" << body;
  fs::permissions(file, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
}

}  // namespace

TestTarget::TestTarget(const fs::path& dir, const fs::path& fake_systemctl)
    : root_(dir / "root"), shims_(dir / "shims"), fake_systemctl_(fake_systemctl) {
  for (const char* d : {"var/lib/dpkg/info", "var/lib/dpkg/updates", "var/lib/dpkg/triggers",
                        "var/log", "etc/autochroma", "tmp"}) {
    fs::create_directories(root_ / d);
  }
  std::ofstream(root_ / "var/lib/dpkg/status");
  std::ofstream(root_ / "var/lib/dpkg/available");
  // The groups the package's user joins, as a fresh Debian has them.
  std::ofstream(root_ / "etc/passwd") << "root:x:0:0:root:/root:/bin/sh\n";
  std::ofstream(root_ / "etc/group") << "root:x:0:\ndialout:x:20:\nvideo:x:44:\n";
  fs::create_directories(shims_);
  const std::string root = root_.string();
  // --force-depends: the package's libraries are the host's, not in the
  // root's empty database. --log: the host's dpkg.log stays the host's.
  writeShim(shims_ / "dpkg", "exec /usr/bin/dpkg --root=" + root +
                                 " --force-not-root --force-script-chrootless --force-depends"
                                 " --log=" +
                                 root + "/var/log/dpkg.log \"$@\"\n");
  writeShim(shims_ / "dpkg-query",
            "exec /usr/bin/dpkg-query --admindir=" + root + "/var/lib/dpkg \"$@\"\n");
  writeShim(shims_ / "sudo", "echo \"$*\" >> " + (dir / "sudo.log").string() +
                                 "\n[ \"$1\" = -n ] && shift\nexec \"$@\"\n");
  writeShim(shims_ / "systemctl",
            "exec " + fake_systemctl_.string() + " --fake-root " + root + " \"$@\"\n");
  std::ofstream(dir / "sudo.log");
}

TestTarget::~TestTarget() {
  stopService();
}

fs::path TestTarget::inRoot(const std::string& absolute) const {
  return root_.string() + absolute;
}

std::string TestTarget::installedVersion(const std::string& package) const {
  const CommandResult r =
      runCommand({"/usr/bin/dpkg-query", "--admindir=" + root_.string() + "/var/lib/dpkg", "-W",
                  "-f=${Status} ${Version}", package});
  const std::string installed = "install ok installed ";
  if (r.exit_code != 0 || r.output.rfind(installed, 0) != 0) return "";
  return chomp(r.output.substr(installed.size()));
}

std::string TestTarget::unitState(const std::string& unit) const {
  return chomp(
      runCommand({fake_systemctl_.string(), "--fake-root", root_.string(), "is-active", unit})
          .output);
}

std::string TestTarget::mainPid(const std::string& unit) const {
  return chomp(readText(root_ / "run/fake-systemd" / unit / "main-pid"));
}

std::string TestTarget::serviceLog(const std::string& unit) const {
  return readText(root_ / "run/fake-systemd" / unit / "log");
}

std::string TestTarget::sudoLog() const {
  return readText(shims_.parent_path() / "sudo.log");
}

void TestTarget::stopService(const std::string& unit) const {
  runCommand({fake_systemctl_.string(), "--fake-root", root_.string(), "stop", unit});
}

std::map<std::string, std::string> TestTarget::snapshot() const {
  std::map<std::string, std::string> files;
  const std::vector<std::string> changing = {"var/lib/autochroma", "tmp"};
  for (auto it = fs::recursive_directory_iterator(root_); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = fs::relative(it->path(), root_).string();
    bool skip = false;
    for (const std::string& c : changing)
      skip = skip || rel == c;
    if (skip) {
      it.disable_recursion_pending();
      continue;
    }
    const std::string name = it->path().filename().string();
    if (rel.rfind("run/fake-systemd/", 0) == 0 &&
        (name == "log" || name == "watchdog-pings" || name == "status" || name == "lock")) {
      continue;
    }
    if (it->is_regular_file()) files[rel] = readText(it->path());
    if (it->is_directory()) files[rel + "/"] = "";
  }
  return files;
}

}  // namespace autochroma::flash_test
