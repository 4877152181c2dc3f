// Data files are found from any working directory: as given, in the installed
// data directory, or in the source tree above a binary in a build tree.
#include "app/data_path.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace autochroma::app {
namespace {

namespace fs = std::filesystem;

// Runs the test body in an empty temporary directory, then returns.
class DataPath : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    std::string pattern = (fs::temp_directory_path() / "autochroma-data-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(previous_);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path previous_;
  fs::path dir_;
};

TEST_F(DataPath, AWorldIsFoundFromADirectoryThatHasNone) {
  ASSERT_FALSE(fs::exists("worlds/lab.textproto"));
  const std::string found = findDataFile("worlds/lab.textproto");
  EXPECT_TRUE(fs::exists(found)) << found;
  EXPECT_TRUE(fs::equivalent(found, fs::path(AUTOCHROMA_SOURCE_DIR) / "worlds/lab.textproto"))
      << found;
}

TEST_F(DataPath, APathThatExistsHereIsTakenAsGiven) {
  fs::create_directories("worlds");
  {
    std::FILE* f = std::fopen("worlds/lab.textproto", "w");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
  }
  EXPECT_EQ(findDataFile("worlds/lab.textproto"), "worlds/lab.textproto");
}

TEST_F(DataPath, AMissingFileIsReturnedAsTypedForTheError) {
  EXPECT_EQ(findDataFile("worlds/no-such-world.textproto"), "worlds/no-such-world.textproto");
  EXPECT_EQ(findDataFile("/no/such/world.textproto"), "/no/such/world.textproto");
  EXPECT_EQ(findDataFile(""), "");
}

TEST_F(DataPath, TheSearchPathStartsWithThePathThenTheInstalledDataDirectory) {
  const auto places = dataSearchPath("worlds/lab.textproto");
  ASSERT_GE(places.size(), 3U);
  EXPECT_EQ(places[0], "worlds/lab.textproto");
  EXPECT_NE(places[1].find("share/autochroma/worlds/lab.textproto"), std::string::npos)
      << places[1];
  EXPECT_EQ(dataSearchPath("/abs/w.textproto").size(), 1U);
}

}  // namespace
}  // namespace autochroma::app
