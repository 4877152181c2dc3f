#include "test_debs.hpp"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "run_command.hpp"
#include "test_support.hpp"

namespace autochroma::flash_test {
namespace fs = std::filesystem;

namespace {

void writeExecutable(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::trunc) << text;
  fs::permissions(file, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
}

void run(const std::vector<std::string>& argv, const std::string& what) {
  const CommandResult r = runCommand(argv);
  if (r.exit_code != 0) throw std::runtime_error(what + ": " + r.output);
}

}  // namespace

std::string TestDebs::hostArchitecture() {
  std::string arch = runCommand({"/usr/bin/dpkg", "--print-architecture"}).output;
  while (!arch.empty() && arch.back() == '\n')
    arch.pop_back();
  return arch;
}

TestDebs::TestDebs(const fs::path& dir, const fs::path& package, const fs::path& silent)
    : dir_(dir), package_(package), silent_(silent) {
  fs::create_directories(dir_);
}

fs::path TestDebs::build(const std::string& version, Flaw flaw) const {
  const fs::path tree = dir_ / ("tree-" + version);
  fs::remove_all(tree);
  run({"/usr/bin/dpkg-deb", "-R", package_.string(), tree.string()},
      "dpkg-deb -R " + package_.string());
  const std::string control = std::regex_replace(
      readText(tree / "DEBIAN/control"), std::regex("\nVersion: [^\n]*"), "\nVersion: " + version);
  std::ofstream(tree / "DEBIAN/control", std::ios::trunc) << control;
  std::ofstream(tree / "etc/autochroma/robot.textproto", std::ios::app)
      << "# as autochroma " << version << " ships it\n";
  const fs::path bin = tree / "usr/bin/autochroma";
  if (flaw == Flaw::kFirmwareSilent) {
    fs::copy_file(silent_, bin, fs::copy_options::overwrite_existing);
  }
  if (flaw == Flaw::kFirmwareExitsAtStart) {
    writeExecutable(bin, "#!/bin/sh\necho \"autochroma " + version +
                             ": a broken build: exits at start\" >&2\nexit 1\n");
  }
  if (flaw == Flaw::kPostinstFails) {
    writeExecutable(tree / "DEBIAN/postinst", "#!/bin/sh\necho \"autochroma " + version +
                                                  " postinst: cannot set up\" >&2\nexit 1\n");
  }
  // The checksums dpkg --verify reads, for the files changed above.
  run({"/bin/sh", "-c",
       "cd '" + tree.string() +
           "' && find . -type f ! -path './DEBIAN/*' -printf '%P\\0' | sort -z | "
           "xargs -0 md5sum > DEBIAN/md5sums"},
      "md5sums of " + version);
  const fs::path deb = dir_ / ("autochroma_" + version + "_" + hostArchitecture() + ".deb");
  // gzip -1: xz of the firmware would be most of the test's time.
  run({"/usr/bin/dpkg-deb", "--root-owner-group", "-Zgzip", "-z1", "--build", tree.string(),
       deb.string()},
      "dpkg-deb --build " + version);
  fs::remove_all(tree);
  return deb;
}

}  // namespace autochroma::flash_test
