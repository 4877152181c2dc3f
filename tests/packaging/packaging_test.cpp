// The Debian packages `make package` builds (docs/packaging.md), as the
// `packages_built` fixture made them from this build: what each holds, that
// lintian has nothing to say, and a whole life in a root made for the test:
// install, a changed conffile and a learnt state, an upgrade, removal and
// purge. Then the unit through systemd-analyze verify.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "packaging/package_tools.hpp"

namespace fs = std::filesystem;
using autochroma::testing::debOf;
using autochroma::testing::dpkgIn;
using autochroma::testing::quoted;
using autochroma::testing::readText;
using autochroma::testing::sh;

namespace {

fs::path workDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("packaging-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contents(const fs::path& deb) {
  return sh("dpkg-deb -c " + quoted(deb)).output;
}
std::string field(const fs::path& deb, const std::string& name) {
  return sh("dpkg-deb -f " + quoted(deb) + " " + name).output;
}
std::string installedVersion(const fs::path& root) {
  return sh("dpkg-query --admindir=" + quoted(root / "var/lib/dpkg") +
            " -W -f='${Version} ${Status}' autochroma")
      .output;
}

TEST(Packages, TheFirmwarePackageHoldsTheServiceAndNotTheSimulator) {
  const fs::path deb = debOf("autochroma");
  ASSERT_TRUE(fs::exists(deb)) << deb;
  const std::string files = contents(deb);
  for (const char* f :
       {"./usr/bin/autochroma\n", "./usr/lib/autochroma/libautochroma-opencv-io.so\n",
        "./lib/systemd/system/autochroma.service\n", "./lib/udev/rules.d/60-autochroma.rules\n",
        "./usr/lib/sysusers.d/autochroma.conf\n", "./usr/lib/tmpfiles.d/autochroma.conf\n",
        "./etc/autochroma/robot.textproto\n", "./etc/autochroma/world.textproto\n",
        "./etc/autochroma/params.txt\n", "./usr/share/autochroma/worlds/lab.textproto\n",
        "./usr/share/doc/autochroma/copyright\n", "./usr/share/man/man1/autochroma.1.gz\n"}) {
    EXPECT_NE(files.find(f), std::string::npos) << f << " missing from\n" << files;
  }
  EXPECT_EQ(files.find("autochroma-sim"), std::string::npos);
  EXPECT_EQ(files.find("autochroma-lab"), std::string::npos);
  // dpkg-shlibdeps's Depends, and systemd for the user and the directory.
  const std::string depends = field(deb, "Depends");
  for (const char* d :
       {"systemd", "libc6", "libopencv-core406", "libprotobuf32", "libsystemd0", "libserialport0"})
    EXPECT_NE(depends.find(d), std::string::npos) << d << " not in " << depends;
  const std::string conffiles =
      sh("dpkg-deb --ctrl-tarfile " + quoted(deb) + " | tar -xO ./conffiles").output;
  EXPECT_EQ(conffiles,
            "/etc/autochroma/robot.textproto\n/etc/autochroma/world.textproto\n"
            "/etc/autochroma/params.txt\n");

  // The packaged firmware has no simulator: with no robot description it
  // has nothing to run on.
  const fs::path dir = workDir("nosim");
  ASSERT_EQ(sh("dpkg-deb -x " + quoted(deb) + " " + quoted(dir)).status, 0);
  const auto run = sh(quoted(dir / "usr/bin/autochroma") + " run --world lab.textproto");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("needs --robot FILE"), std::string::npos) << run.output;
  // Stripped: no symbol table (install(PROGRAMS) is not stripped by itself).
  EXPECT_EQ(sh("readelf -S " + quoted(dir / "usr/bin/autochroma")).output.find(".symtab"),
            std::string::npos);
}

TEST(Packages, TheGroundStationAndLabPackagesHoldTheirTools) {
  const std::string gs = contents(debOf("autochroma-gs"));
  EXPECT_NE(gs.find("./usr/bin/autochroma-gs\n"), std::string::npos) << gs;
  EXPECT_NE(gs.find("./usr/bin/autochroma-flash\n"), std::string::npos) << gs;
  EXPECT_NE(field(debOf("autochroma-gs"), "Depends").find("openssh-client"), std::string::npos);
  const fs::path lab = debOf("autochroma-lab");
  const std::string files = contents(lab);
  EXPECT_NE(files.find("./usr/bin/autochroma-lab\n"), std::string::npos) << files;
  EXPECT_NE(files.find("./usr/bin/autochroma-sim\n"), std::string::npos) << files;
  // The worlds and the plugin are the firmware package's, at this version.
  EXPECT_NE(
      field(lab, "Depends").find(std::string("autochroma (= ") + AUTOCHROMA_DEB_VERSION + ")"),
      std::string::npos)
      << field(lab, "Depends");
}

TEST(Packages, LintianHasNothingToSay) {
  if (sh("command -v lintian").status != 0) GTEST_SKIP() << "lintian is not installed";
  // Each override in packaging/lintian/ says why; anything else fails.
  const auto r = sh("lintian --fail-on error,warning --tag-display-limit 0 " +
                    quoted(debOf("autochroma")) + " " + quoted(debOf("autochroma-gs")) + " " +
                    quoted(debOf("autochroma-lab")) + " 2>&1 | grep -v 'running with root privileges'");
  EXPECT_EQ(r.output, "") << r.output;
}

TEST(Packages, UpgradesKeepTheStateAndTheAdminsEditsAndOnlyPurgeRemovesThem) {
  const fs::path work = workDir("life");
  const fs::path root = work / "root";
  autochroma::testing::makeDpkgRoot(root);
  const auto installed = dpkgIn(root, "-i " + quoted(debOf("autochroma")));
  ASSERT_EQ(installed.status, 0) << installed.output;
  EXPECT_EQ(installedVersion(root), std::string(AUTOCHROMA_DEB_VERSION) + " install ok installed");

  // postinst: the system user in dialout and video, its state directory,
  // and the service enabled for boot; all inside the root.
  const std::string passwd = readText(root / "etc/passwd");
  EXPECT_NE(passwd.find("autochroma:x:"), std::string::npos) << passwd;
  EXPECT_NE(passwd.find(":/var/lib/autochroma:/usr/sbin/nologin"), std::string::npos) << passwd;
  const std::string group = readText(root / "etc/group");
  EXPECT_NE(group.find("dialout:x:20:autochroma"), std::string::npos) << group;
  EXPECT_NE(group.find("video:x:44:autochroma"), std::string::npos) << group;
  EXPECT_TRUE(fs::is_directory(root / "var/lib/autochroma"));
  EXPECT_EQ(fs::status(root / "var/lib/autochroma").permissions() & fs::perms::all,
            fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  EXPECT_TRUE(
      fs::is_symlink(root / "etc/systemd/system/multi-user.target.wants/autochroma.service"));

  // The admin describes the robot; the robot learns.
  std::ofstream(root / "etc/autochroma/robot.textproto", std::ios::app) << "# this robot: edited\n";
  std::ofstream(root / "var/lib/autochroma/journal.bin") << "learnt";
  const std::string edited = readText(root / "etc/autochroma/robot.textproto");

  const fs::path v2 = autochroma::testing::repack(debOf("autochroma"), "9.0.0-1", work);
  ASSERT_FALSE(v2.empty());
  const auto upgraded = dpkgIn(root, "-i " + quoted(v2));
  ASSERT_EQ(upgraded.status, 0) << upgraded.output;
  EXPECT_EQ(installedVersion(root), "9.0.0-1 install ok installed");
  EXPECT_EQ(readText(root / "etc/autochroma/robot.textproto"), edited);
  EXPECT_EQ(readText(root / "var/lib/autochroma/journal.bin"), "learnt");

  // Removed, the learnt state and the edited description stay.
  const auto removed = dpkgIn(root, "-r autochroma");
  ASSERT_EQ(removed.status, 0) << removed.output;
  EXPECT_FALSE(fs::exists(root / "usr/bin/autochroma"));
  EXPECT_FALSE(fs::exists(root / "etc/systemd/system/multi-user.target.wants/autochroma.service"));
  EXPECT_EQ(readText(root / "var/lib/autochroma/journal.bin"), "learnt");
  EXPECT_EQ(readText(root / "etc/autochroma/robot.textproto"), edited);

  // Purged, they go.
  const auto purged = dpkgIn(root, "-P autochroma");
  ASSERT_EQ(purged.status, 0) << purged.output;
  EXPECT_FALSE(fs::exists(root / "var/lib/autochroma"));
  EXPECT_FALSE(fs::exists(root / "etc/autochroma/robot.textproto"));
}

TEST(Packages, TheUnitPassesSystemdAnalyzeVerify) {
  if (sh("command -v systemd-analyze").status != 0) GTEST_SKIP() << "systemd is not installed";
  const fs::path work = workDir("verify");
  const fs::path root = work / "root";
  autochroma::testing::makeDpkgRoot(root);
  ASSERT_EQ(dpkgIn(root, "-i " + quoted(debOf("autochroma"))).status, 0);
  // The units ours names (multi-user.target, network-online.target, ...)
  // are systemd's: the root gets this machine's, not ours.
  ASSERT_EQ(sh("cp -an /lib/systemd/system/. " + quoted(root / "lib/systemd/system")).status, 0);
  const std::string verify = "systemd-analyze verify --man=no --root=" + quoted(root);
  const auto r = sh(verify + " autochroma.service");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "") << r.output;  // warnings ("Unknown key") do not fail the command

  // The check can fail: a misspelt key and bad device rights are reported.
  const fs::path unit = root / "lib/systemd/system/autochroma.service";
  ASSERT_EQ(sh("sed -i 's/^Type=notify/Tpye=notify/' " + quoted(unit)).status, 0);
  EXPECT_NE(sh(verify + " autochroma.service").output.find("Unknown key"), std::string::npos);
}

}  // namespace
