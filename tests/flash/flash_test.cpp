// scripts/autochroma-flash end to end (docs/flash.md): over ssh to an sshd
// started here on 127.0.0.1, into a root made for the test, where a fake
// systemctl runs the package's unit. The package is the build's own (the
// `packages_built` fixture), repacked as each version; its firmware runs on
// real camera frames, and its HEARTBEATs come to the flash command over UDP
// on 127.0.0.1, as they would come to an operator's laptop. Broken versions
// are the same package with a firmware that exits at start, or one that
// starts but never sends telemetry.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "run_command.hpp"
#include "test_debs.hpp"
#include "test_sshd.hpp"
#include "test_support.hpp"
#include "test_target.hpp"

namespace autochroma::flash_test {
namespace {

namespace fs = std::filesystem;

constexpr int kSystemId = 7;
// What a silent firmware costs; a good one is heard within about a second
// of READY=1, so this leaves room for a loaded machine.
constexpr int kHeartbeatTimeout_s = 8;

class FlashTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string why = TestSshd::unavailableReason(); !why.empty()) GTEST_SKIP() << why;
    std::string pattern = ::testing::TempDir() + "flash-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    target_ = std::make_unique<TestTarget>(dir_, FAKE_SYSTEMCTL);
    sshd_ = std::make_unique<TestSshd>(dir_ / "ssh", target_->shimDir());
    ASSERT_TRUE(sshd_->start()) << sshd_->error();
    telemetry_port_ = freeLoopbackPort(SOCK_DGRAM);
    ASSERT_GT(telemetry_port_, 0);
    writeRobotDescription();
    const fs::path package =
        fs::path(AUTOCHROMA_TEST_PACKAGES) /
        ("autochroma_" AUTOCHROMA_DEB_VERSION "_" + TestDebs::hostArchitecture() + ".deb");
    ASSERT_TRUE(fs::exists(package)) << package << ": made by the packages_built fixture";
    debs_ = std::make_unique<TestDebs>(dir_ / "debs", package, SILENT_FIRMWARE);
  }

  void TearDown() override {
    target_.reset();  // stops the service
    sshd_.reset();
    if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
    if (HasFailure()) std::cout << "kept for a look: " << dir_ << "\n";
  }

  // The robot's own description, written before anything is installed, as
  // a team writes theirs: a camera on real frames, fixed joints, telemetry
  // to this machine, the state in the root's /var/lib/autochroma.
  void writeRobotDescription() {
    const fs::path frames = dir_ / "frames";
    fs::create_directories(frames);
    int copied = 0;
    for (const auto& e : fs::directory_iterator(AUTOCHROMA_SOURCE_DIR "/testdata/realdata/dev")) {
      const std::string f = e.path().filename().string();
      if (f.find("_cam0_") == std::string::npos || f.find("_mask") != std::string::npos) continue;
      fs::copy_file(e.path(), frames / f);
      if (++copied == 3) break;
    }
    ASSERT_EQ(copied, 3);
    robot_text_ =
        "# This robot's own description, edited on the robot.\n"
        "name: \"flash-test-desk\"\nsystem_id: " +
        std::to_string(kSystemId) + "\ncamera {\n  video { path: \"" + frames.string() +
        "\" pacing: REALTIME loop: true }\n"
        "  width_px: 304 height_px: 400 frame_rate_hz: 30\n"
        "  fov_horizontal_deg: 60 fov_vertical_deg: 75\n  mount { height_m: 0.3 }\n}\n"
        "joints { fixed {} }\n"
        "telemetry { url: \"udp://127.0.0.1:" +
        std::to_string(telemetry_port_) + "\" }\nstate_dir: \"" +
        target_->inRoot("/var/lib/autochroma").string() + "\"\n";
    std::ofstream(target_->inRoot("/etc/autochroma/robot.textproto")) << robot_text_;
  }

  CommandResult flash(const std::vector<std::string>& extra) {
    std::vector<std::string> argv = {AUTOCHROMA_SOURCE_DIR "/scripts/autochroma-flash"};
    const auto option = [&argv](const std::string& name, const std::string& value) {
      argv.push_back(name);
      argv.push_back(value);
    };
    option("--ssh-config", sshd_->clientConfig().string());
    option("--identity", sshd_->identity().string());
    option("--port", std::to_string(sshd_->port()));
    option("--listen", "udp-listen://127.0.0.1:" + std::to_string(telemetry_port_));
    option("--timeout", std::to_string(kHeartbeatTimeout_s));
    option("--sysid", std::to_string(kSystemId));
    option("--remote-cache", target_->inRoot("/var/cache/autochroma-flash").string());
    option("--gs", AUTOCHROMA_GS_BINARY);
    argv.insert(argv.end(), extra.begin(), extra.end());
    argv.push_back("root@127.0.0.1");
    const auto started = std::chrono::steady_clock::now();
    CommandResult r = runCommand(argv);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
    std::cout << "autochroma-flash";
    for (const std::string& e : extra)
      std::cout << " " << fs::path(e).filename().string();
    std::cout << ": exit " << r.exit_code << " in " << took.count() << " s\n";
    if (std::getenv("FLASH_TEST_VERBOSE") != nullptr) std::cout << r.output;
    return r;
  }
  CommandResult flashDeb(const fs::path& deb, std::vector<std::string> extra = {}) {
    extra.insert(extra.begin(), {"--deb", deb.string()});
    return flash(extra);
  }

  // What every healthy step leaves: the version installed, the unit active,
  // the robot's own description and what it learnt still there.
  void expectHealthy(const std::string& version, const CommandResult& r) {
    EXPECT_EQ(target_->installedVersion(), version) << r.output;
    EXPECT_EQ(target_->unitState(), "active") << r.output << target_->serviceLog();
    EXPECT_EQ(readText(target_->inRoot("/etc/autochroma/robot.textproto")), robot_text_);
    EXPECT_EQ(readText(target_->inRoot("/var/lib/autochroma/operator-note.txt")), "keep me\n");
    EXPECT_TRUE(fs::exists(target_->inRoot("/var/lib/autochroma/params.bin"))) << r.output;
  }

  std::string cached() const {
    std::string names;
    const fs::path cache = target_->inRoot("/var/cache/autochroma-flash");
    if (!fs::exists(cache)) return names;
    std::vector<std::string> all;
    for (const auto& e : fs::directory_iterator(cache))
      all.push_back(e.path().filename().string());
    std::sort(all.begin(), all.end());
    for (const std::string& n : all)
      names += n + " ";
    return names;
  }

  fs::path dir_;
  std::unique_ptr<TestTarget> target_;
  std::unique_ptr<TestSshd> sshd_;
  std::unique_ptr<TestDebs> debs_;
  int telemetry_port_ = 0;
  std::string robot_text_;
};

TEST_F(FlashTest, UpgradesRollsBackABrokenVersionAndKeepsStateAndConfig) {
  const std::string arch = TestDebs::hostArchitecture();
  // 1. The first install: the robot's description is kept (a conffile it
  //    already had), the service starts and is heard.
  CommandResult r = flashDeb(debs_->build("1.0"), {"--sudo"});
  ASSERT_EQ(r.exit_code, 0) << r.output << target_->serviceLog();
  EXPECT_NE(r.output.find("[arch] root@127.0.0.1: " + arch), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first install of autochroma 1.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("HEARTBEAT from sysid 7"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("done: root@127.0.0.1 runs autochroma 1.0, healthy"), std::string::npos)
      << r.output;
  std::ofstream(target_->inRoot("/var/lib/autochroma/operator-note.txt")) << "keep me\n";
  expectHealthy("1.0", r);
  // --sudo: the privileged steps went through sudo -n, the queries did not.
  const std::string sudo = target_->sudoLog();
  EXPECT_NE(sudo.find("-n dpkg --force-confdef --force-confold -i "), std::string::npos) << sudo;
  EXPECT_NE(sudo.find("-n systemctl restart autochroma"), std::string::npos) << sudo;
  EXPECT_EQ(sudo.find("is-active"), std::string::npos) << sudo;

  // 2. A good upgrade.
  const std::string pid1 = target_->mainPid();
  r = flashDeb(debs_->build("2.0"));
  ASSERT_EQ(r.exit_code, 0) << r.output << target_->serviceLog();
  EXPECT_NE(r.output.find("autochroma 1.0 -> 2.0; back to 1.0 if the check fails"),
            std::string::npos)
      << r.output;
  expectHealthy("2.0", r);
  EXPECT_NE(target_->mainPid(), pid1) << "the service was not restarted";
  // The package's new description is beside the robot's, not over it.
  EXPECT_NE(readText(target_->inRoot("/etc/autochroma/robot.textproto.dpkg-dist"))
                .find("# as autochroma 2.0 ships it"),
            std::string::npos);
  EXPECT_EQ(cached(), "autochroma_1.0_" + arch + ".deb autochroma_2.0_" + arch + ".deb history ");

  // 3. A version whose firmware exits at start: the restart fails, and 2.0
  //    is reinstalled (a downgrade), restarted and heard again.
  r = flashDeb(debs_->build("3.0", Flaw::kFirmwareExitsAtStart));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  // systemctl's failed start job, and the service's last words with it.
  EXPECT_NE(r.output.find("[restart] failed on root@127.0.0.1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a broken build: exits at start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[rollback] root@127.0.0.1: autochroma 3.0 failed ("), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("reinstalling autochroma 2.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("done: root@127.0.0.1 is back on autochroma 2.0, healthy"),
            std::string::npos)
      << r.output;
  expectHealthy("2.0", r);
  EXPECT_EQ(cached(), "autochroma_1.0_" + arch + ".deb autochroma_2.0_" + arch + ".deb history ")
      << "the broken package stays in the cache";

  // 4. A version that starts but sends no telemetry: only the HEARTBEAT
  //    check can tell, after --timeout; rolled back the same way.
  r = flashDeb(debs_->build("4.0", Flaw::kFirmwareSilent));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("[health] root@127.0.0.1: autochroma is active"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("[health] failed: no HEARTBEAT from sysid 7"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("back on autochroma 2.0, healthy"), std::string::npos) << r.output;
  expectHealthy("2.0", r);

  // 5. --rollback by hand: back to 1.0, then nothing older to go to.
  r = flash({"--rollback"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rollback asked for; reinstalling autochroma 1.0"), std::string::npos)
      << r.output;
  expectHealthy("1.0", r);
  EXPECT_EQ(cached(), "autochroma_1.0_" + arch + ".deb history ");
  r = flash({"--rollback"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("nothing to roll back to"), std::string::npos) << r.output;
  EXPECT_EQ(target_->installedVersion(), "1.0");
  EXPECT_EQ(target_->unitState(), "active");
}

TEST_F(FlashTest, DryRunPrintsEachStepAndChangesNothing) {
  const fs::path v1 = debs_->build("1.0");
  const auto empty = target_->snapshot();
  CommandResult r = flashDeb(v1, {"--dry-run"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dry run: nothing was changed on root@127.0.0.1"), std::string::npos)
      << r.output;
  EXPECT_TRUE(target_->snapshot() == empty) << r.output;
  EXPECT_EQ(target_->installedVersion(), "");

  ASSERT_EQ(flashDeb(v1).exit_code, 0);
  const auto installed = target_->snapshot();
  const std::string pid = target_->mainPid();
  r = flashDeb(debs_->build("2.0"), {"--dry-run"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // Each step, with the exact command it would run.
  for (const std::string step :
       {"[ssh] each command on root@127.0.0.1 runs as: ssh -n -F ",
        "[copy] would run on root@127.0.0.1: mkdir -p -m 0755 ",
        "[install] would run on root@127.0.0.1: dpkg --force-confdef --force-confold -i ",
        "[restart] would run on root@127.0.0.1: systemctl restart autochroma",
        "[health] would listen: " AUTOCHROMA_GS_BINARY " --headless udp-listen://127.0.0.1:",
        "if the check fails: [rollback] to 1.0 from "}) {
    EXPECT_NE(r.output.find(step), std::string::npos) << step << "\n" << r.output;
  }
  // From a directory of packages: the newest for the robot's architecture.
  r = flash({"--package-dir", (dir_ / "debs").string(), "--dry-run"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[package] " + (dir_ / "debs/autochroma_2.0_").string()),
            std::string::npos)
      << r.output;
  fs::create_directories(dir_ / "empty");
  r = flash({"--package-dir", (dir_ / "empty").string(), "--dry-run"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no autochroma .deb for " + TestDebs::hostArchitecture() + " in " +
                          (dir_ / "empty").string() + "; build one with: make -C "),
            std::string::npos)
      << r.output;
  r = flash({"--rollback", "--dry-run"});
  EXPECT_EQ(r.exit_code, 1) << r.output;  // one version flashed: nothing to roll back to
  EXPECT_TRUE(target_->snapshot() == installed);
  EXPECT_EQ(target_->mainPid(), pid) << "the service was restarted";
  EXPECT_EQ(target_->installedVersion(), "1.0");
}

TEST_F(FlashTest, ABrokenFirstInstallSaysThereIsNothingToRollBackTo) {
  const CommandResult r = flashDeb(debs_->build("1.0", Flaw::kFirmwareExitsAtStart));
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("[rollback] nothing to roll back to: no version was flashed"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(target_->installedVersion(), "1.0");
  EXPECT_EQ(target_->unitState(), "failed");
}

// dpkg -i itself fails (here the postinst, on a robot most often a missing
// dependency): dpkg's words are shown, and the previous version goes back.
TEST_F(FlashTest, AFailedInstallIsShownAndRolledBack) {
  ASSERT_EQ(flashDeb(debs_->build("1.0")).exit_code, 0);
  std::ofstream(target_->inRoot("/var/lib/autochroma/operator-note.txt")) << "keep me\n";
  const CommandResult r = flashDeb(debs_->build("2.0", Flaw::kPostinstFails));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("[install] failed on root@127.0.0.1: dpkg --force-confdef "
                          "--force-confold -i "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("    autochroma 2.0 postinst: cannot set up"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("autochroma 2.0 failed (dpkg -i failed); reinstalling autochroma 1.0"),
            std::string::npos)
      << r.output;
  expectHealthy("1.0", r);
}

// --sysid: the robot heard must be the one flashed (here it says 7).
TEST_F(FlashTest, AHeartbeatFromAnotherSystemDoesNotCount) {
  const CommandResult r = flashDeb(debs_->build("1.0"), {"--sysid", "8"});
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("[health] a HEARTBEAT from another system (not 8): "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("[health] failed: no HEARTBEAT from sysid 8"), std::string::npos)
      << r.output;
}

TEST_F(FlashTest, APackageForAnotherArchitectureIsRefusedBeforeCopying) {
  const fs::path deb = debs_->build("1.0");
  const fs::path other = dir_ / "autochroma_1.0_otherarch.deb";
  // The same package, relabelled for another architecture.
  const fs::path stage = dir_ / "relabel";
  ASSERT_EQ(runCommand({"/usr/bin/dpkg-deb", "-R", deb.string(), stage.string()}).exit_code, 0);
  {
    std::string control = readText(stage / "DEBIAN/control");
    const std::string arch = "Architecture: " + TestDebs::hostArchitecture();
    control.replace(control.find(arch), arch.size(), "Architecture: otherarch");
    std::ofstream(stage / "DEBIAN/control", std::ios::trunc) << control;
  }
  ASSERT_EQ(runCommand({"/usr/bin/dpkg-deb", "--root-owner-group", "-Zgzip", "-z1", "-b",
                        stage.string(), other.string()})
                .exit_code,
            0);
  const CommandResult r = flashDeb(other);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("Architecture is otherarch, but root@127.0.0.1 is " +
                          TestDebs::hostArchitecture()),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(target_->inRoot("/var/cache/autochroma-flash")));
  EXPECT_EQ(target_->installedVersion(), "");
}

}  // namespace
}  // namespace autochroma::flash_test
