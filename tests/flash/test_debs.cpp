#include "test_debs.hpp"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "run_command.hpp"

namespace autochroma::flash_test {
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeExecutable(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::trunc) << text;
  fs::permissions(file, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
}

// The package's own robot description: what a fresh robot starts from. The
// test's robot has its own, written before the first install.
std::string shippedRobot(const std::string& version) {
  return "# /etc/autochroma/robot.textproto as autochroma " + version +
         " ships it: edit it to your robot.\nname: \"packaged\"\njoints { fixed {} }\n";
}

}  // namespace

std::string TestDebs::hostArchitecture() {
  std::string arch = runCommand({"/usr/bin/dpkg", "--print-architecture"}).output;
  while (!arch.empty() && arch.back() == '\n')
    arch.pop_back();
  return arch;
}

TestDebs::TestDebs(const fs::path& dir, const fs::path& good, const fs::path& silent,
                   const fs::path& world, const std::string& unit_text)
    : dir_(dir), base_(dir / "base"), good_(good), silent_(silent) {
  fs::remove_all(base_);
  for (const char* d : {"DEBIAN", "usr/bin", "lib/systemd/system", "etc/autochroma"})
    fs::create_directories(base_ / d);
  std::ofstream(base_ / "DEBIAN/control")
      << "Package: autochroma\nVersion: 0\nArchitecture: " << hostArchitecture() << "\n"
      << "Maintainer: autochroma flash test <flash-test@localhost>\n"
      << "Section: misc\nPriority: optional\n"
      << "Description: the flash test's stand-in for the autochroma package\n"
      << " The layout of the real package: the firmware, its unit, /etc/autochroma.\n";
  std::ofstream(base_ / "DEBIAN/conffiles")
      << "/etc/autochroma/robot.textproto\n/etc/autochroma/world.textproto\n";
  // As the real postinst: paths under $DPKG_ROOT.
  writeExecutable(base_ / "DEBIAN/postinst",
                  "#!/bin/sh\nset -e\nmkdir -p \"${DPKG_ROOT:-}/var/lib/autochroma\"\n");
  std::ofstream(base_ / "lib/systemd/system/autochroma.service") << unit_text;
  fs::copy_file(world, base_ / "etc/autochroma/world.textproto");
  std::ofstream(base_ / "etc/autochroma/robot.textproto") << shippedRobot("0");
}

fs::path TestDebs::build(const std::string& version, Firmware firmware) const {
  const fs::path stage = dir_ / ("stage-" + version);
  fs::remove_all(stage);
  fs::copy(base_, stage, fs::copy_options::recursive);
  const std::string control = std::regex_replace(
      readText(stage / "DEBIAN/control"), std::regex("\nVersion: [^\n]*"), "\nVersion: " + version);
  std::ofstream(stage / "DEBIAN/control", std::ios::trunc) << control;
  std::ofstream(stage / "etc/autochroma/robot.textproto", std::ios::trunc) << shippedRobot(version);
  const fs::path bin = stage / "usr/bin/autochroma";
  fs::remove(bin);
  switch (firmware) {
    case Firmware::kGood:
      fs::copy_file(good_, bin);
      break;
    case Firmware::kSilent:
      fs::copy_file(silent_, bin);
      break;
    case Firmware::kExitsAtStart:
      writeExecutable(bin, "#!/bin/sh\necho \"autochroma " + version +
                               ": a broken build: exits at start\" >&2\nexit 1\n");
      break;
  }
  const fs::path deb = dir_ / ("autochroma_" + version + "_" + hostArchitecture() + ".deb");
  // gzip -1: the firmware is megabytes, and xz would be most of the test.
  const CommandResult r = runCommand({"/usr/bin/dpkg-deb", "--root-owner-group", "-Zgzip", "-z1",
                                      "--build", stage.string(), deb.string()});
  if (r.exit_code != 0) throw std::runtime_error("dpkg-deb --build " + version + ": " + r.output);
  fs::remove_all(stage);
  return deb;
}

}  // namespace autochroma::flash_test
