// The flash test's fake systemd reads units as systemd does, far enough for
// the package's own unit (packaging/systemd/autochroma.service).
#include "fake_unit.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace autochroma::flash_test {
namespace {

namespace fs = std::filesystem;

TEST(FakeUnit, AbsolutePathsMoveIntoTheRoot) {
  EXPECT_EQ(mapIntoRoot("/r", "/usr/bin/autochroma"), "/r/usr/bin/autochroma");
  EXPECT_EQ(mapIntoRoot("/r", "--out=/var/lib/x"), "--out=/r/var/lib/x");
  EXPECT_EQ(mapIntoRoot("/r", "run"), "run");
  EXPECT_EQ(mapIntoRoot("/r", "a=/b"), "a=/b") << "only an option's value is a path";
}

TEST(FakeUnit, WordsSplitAsSystemdSplitsThem) {
  EXPECT_EQ(splitUnitWords("/bin/x  run \"a b\" 'c d' e\\ f"),
            (std::vector<std::string>{"/bin/x", "run", "a b", "c d", "e f"}));
  EXPECT_EQ(splitUnitWords("  "), std::vector<std::string>{});
}

TEST(FakeUnit, TimeSpans) {
  EXPECT_EQ(parseTimeSpan("10"), 10.0);
  EXPECT_EQ(parseTimeSpan("500ms"), 0.5);
  EXPECT_EQ(parseTimeSpan("1min 30s"), 90.0);
  EXPECT_EQ(parseTimeSpan("infinity"), 0.0);
  EXPECT_FALSE(parseTimeSpan("soon"));
}

TEST(FakeUnit, ReadsTheServiceSectionWithContinuationsAndSpecifiers) {
  const fs::path root = fs::path(::testing::TempDir()) / ("fake-unit-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "lib/systemd/system");
  std::ofstream(root / "lib/systemd/system/demo.service")
      << "[Unit]\nDescription=x\n# a comment\n[Service]\nType=notify\n"
         "ExecStart=-/usr/bin/demo run \\\n  --state %S/demo --name %n\n"
         "WorkingDirectory=-/var/lib/demo\nStateDirectory=demo\n"
         "Environment=\"A=1 2\" B=3\nTimeoutStartSec=1min\nWatchdogSec=10\n[Install]\n"
         "WantedBy=multi-user.target\n";
  const UnitOrError loaded = loadServiceUnit(root, "demo.service");
  ASSERT_TRUE(loaded.unit) << loaded.error;
  const ServiceUnit& u = *loaded.unit;
  const std::string r = root.string();
  EXPECT_EQ(u.argv, (std::vector<std::string>{r + "/usr/bin/demo", "run", "--state",
                                              r + "/var/lib/demo", "--name", "demo.service"}));
  EXPECT_EQ(u.type, "notify");
  EXPECT_EQ(u.working_dir, r + "/var/lib/demo");
  EXPECT_EQ(u.state_dirs, std::vector<fs::path>{root / "var/lib/demo"});
  EXPECT_EQ(u.environment, (std::vector<std::string>{"A=1 2", "B=3"}));
  EXPECT_EQ(u.start_timeout_s, 60.0);
  EXPECT_EQ(u.watchdog_s, 10.0);
  EXPECT_EQ(loadServiceUnit(root, "absent").error, "Unit absent.service not found.");
  fs::remove_all(root);
}

}  // namespace
}  // namespace autochroma::flash_test
