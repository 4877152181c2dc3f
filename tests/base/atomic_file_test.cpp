#include "base/atomic_file.hpp"

#include <dirent.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace autochroma::base {
namespace {

using ::testing::HasSubstr;

std::span<const uint8_t> bytesOf(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::vector<std::string> listDirectory(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return names;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(d);
  return names;
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "atomic_file_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }

  void TearDown() override {
    if (dir_.empty()) return;
    for (const std::string& name : listDirectory(dir_))
      ::unlink((dir_ + "/" + name).c_str());
    ::rmdir(dir_.c_str());
  }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  std::string dir_;
};

TEST_F(AtomicFile, WriteThenReadRoundTrip) {
  const std::string file = path("map.bin");
  // Binary content, including NUL and 0xFF bytes.
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 1000; ++i)
    bytes.push_back(static_cast<uint8_t>(i * 37 % 256));
  bytes[10] = 0x00;
  bytes[11] = 0xFF;
  ASSERT_TRUE(writeFileAtomically(file, bytes).ok());
  auto read = readFile(file);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read.value(), std::string(bytes.begin(), bytes.end()));
}

TEST_F(AtomicFile, EmptyFile) {
  const std::string file = path("empty");
  ASSERT_TRUE(writeFileAtomically(file, {}).ok());
  auto read = readFile(file);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read.value(), "");
}

TEST_F(AtomicFile, OverwriteReplacesContent) {
  const std::string file = path("colors.txt");
  ASSERT_TRUE(writeFileAtomically(file, bytesOf("a much longer first version\n")).ok());
  ASSERT_TRUE(writeFileAtomically(file, bytesOf("short\n")).ok());
  auto read = readFile(file);
  ASSERT_TRUE(read.ok()) << read.error();
  // The whole old content is gone, not just its first bytes overwritten.
  EXPECT_EQ(read.value(), "short\n");
}

TEST_F(AtomicFile, LeavesNoTemporaryFiles) {
  const std::string file = path("map.bin");
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(writeFileAtomically(file, bytesOf("content " + std::to_string(i))).ok());
  }
  const std::vector<std::string> names = listDirectory(dir_);
  EXPECT_THAT(names, ::testing::ElementsAre("map.bin"));
  for (const std::string& name : names)
    EXPECT_THAT(name, ::testing::Not(HasSubstr(".tmp.")));
}

TEST_F(AtomicFile, FileIsWorldReadable) {
  // mkstemp creates 0600; the writer promises the usual 0644.
  const std::string file = path("map.bin");
  ASSERT_TRUE(writeFileAtomically(file, bytesOf("x")).ok());
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644U);
}

TEST_F(AtomicFile, WriteIntoMissingDirectoryFailsNamingPath) {
  const std::string file = path("no/such/dir/map.bin");
  const Status status = writeFileAtomically(file, bytesOf("data"));
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error(), HasSubstr(file));
  EXPECT_THAT(status.error(), HasSubstr("No such file or directory"));
  EXPECT_THAT(listDirectory(dir_), ::testing::IsEmpty());
}

TEST_F(AtomicFile, ReadMissingFileFailsNamingPath) {
  const std::string file = path("missing.bin");
  auto read = readFile(file);
  ASSERT_FALSE(read.ok());
  EXPECT_THAT(read.error(), HasSubstr(file));
}

TEST_F(AtomicFile, RelativePathInCurrentDirectory) {
  // A path without a slash writes into ".", whose fsync must not trip the writer.
  char* old_cwd = ::getcwd(nullptr, 0);
  ASSERT_NE(old_cwd, nullptr);
  ASSERT_EQ(::chdir(dir_.c_str()), 0);
  const Status status = writeFileAtomically("relative.txt", bytesOf("here"));
  auto read = readFile("relative.txt");
  ASSERT_EQ(::chdir(old_cwd), 0);
  std::free(old_cwd);  // NOLINT(cppcoreguidelines-no-malloc): getcwd allocates with malloc
  ASSERT_TRUE(status.ok()) << status.error();
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read.value(), "here");
}

}  // namespace
}  // namespace autochroma::base
