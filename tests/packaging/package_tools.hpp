// What the packaging tests share: running a shell command and reading what
// it printed, the .debs the `packages_built` fixture made, repacking one at
// another version, and an empty root that dpkg installs into (--root with
// chrootless maintainer scripts, as image builders do), so nothing touches
// this machine's own /etc, /lib or /var.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace autochroma::testing {

struct Shell {
  int status = -1;     // the command's exit status (-1 if it did not run)
  std::string output;  // stdout and stderr
};

inline Shell sh(const std::string& command) {
  Shell r;
  FILE* pipe = popen(("(" + command + ") 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char chunk[4096];
  size_t n = 0;
  while ((n = fread(chunk, 1, sizeof chunk, pipe)) > 0)
    r.output.append(chunk, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string quoted(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// PACKAGE_VERSION_ARCH.deb in the fixture's directory.
inline std::filesystem::path debOf(const std::string& package) {
  const std::string arch = sh("dpkg --print-architecture").output;
  return std::filesystem::path(AUTOCHROMA_TEST_PACKAGES) /
         (package + "_" + AUTOCHROMA_DEB_VERSION + "_" + arch.substr(0, arch.find('\n')) + ".deb");
}

// `deb` rebuilt as `version` (and, when given, with `edit` run in its
// unpacked tree, e.g. to break its firmware): what an upgrade installs.
inline std::filesystem::path repack(const std::filesystem::path& deb, const std::string& version,
                                    const std::filesystem::path& work,
                                    const std::string& edit = "") {
  const std::filesystem::path tree = work / ("tree-" + version);
  const std::filesystem::path out = work / (deb.stem().string() + "-" + version + ".deb");
  std::filesystem::remove_all(tree);
  std::string cmd = "dpkg-deb -R " + quoted(deb) + " " + quoted(tree) +
                    " && sed -i 's/^Version: .*/Version: " + version + "/' " +
                    quoted(tree / "DEBIAN/control");
  if (!edit.empty()) cmd += " && cd " + quoted(tree) + " && " + edit;
  cmd += " && dpkg-deb -b " + quoted(tree) + " " + quoted(out) + " >/dev/null";
  const Shell r = sh(cmd);
  return r.status == 0 ? out : std::filesystem::path();
}

// A root for dpkg --root: an empty database and the groups the package's
// users join (dialout, video), as a fresh Debian has them.
inline void makeDpkgRoot(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  fs::remove_all(root);
  for (const char* d :
       {"var/lib/dpkg/info", "var/lib/dpkg/updates", "var/lib/dpkg/triggers", "etc"})
    fs::create_directories(root / d);
  std::ofstream(root / "var/lib/dpkg/status");
  std::ofstream(root / "etc/passwd") << "root:x:0:0:root:/root:/bin/sh\n";
  std::ofstream(root / "etc/group") << "root:x:0:\ndialout:x:20:\nvideo:x:44:\n";
}

// dpkg on `root`: the maintainer scripts run here with DPKG_ROOT set
// (--force-script-chrootless), and the dependencies are not in the root.
inline Shell dpkgIn(const std::filesystem::path& root, const std::string& args) {
  return sh("dpkg --root=" + quoted(root) +
            " --force-script-chrootless --force-depends --force-not-root " + args);
}

}  // namespace autochroma::testing
