// parseArgs and Args: the option grammar every subcommand shares, and the
// error messages a user sees for a mistyped command line.
#include "app/cli_args.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace autochroma::app {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// argv as main() receives it: "autochroma", the command, then `args`.
class Argv {
 public:
  explicit Argv(std::vector<std::string> args) : storage_{"autochroma", "cmd"} {
    storage_.insert(storage_.end(), args.begin(), args.end());
    for (std::string& s : storage_)
      pointers_.push_back(s.data());
    pointers_.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(storage_.size()); }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> storage_;
  std::vector<char*> pointers_;
};

const ArgSpec kSpec{{"out", "seed", "map"}, {"verbose"}};

base::Expected<Args> parse(std::vector<std::string> args, const ArgSpec& spec = kSpec) {
  Argv argv(std::move(args));
  return parseArgs(argv.argc(), argv.argv(), 2, spec);
}

TEST(ParseArgs, NothingGivesEmptyArgs) {
  const auto args = parse({});
  ASSERT_TRUE(args) << args.error();
  EXPECT_THAT(args.value().options, IsEmpty());
  EXPECT_THAT(args.value().flags, IsEmpty());
  EXPECT_THAT(args.value().positional, IsEmpty());
}

TEST(ParseArgs, StartsAtFirst) {
  // argv[0] and argv[1] (program and command) are not arguments of the command.
  const auto args = parse({"image.png"});
  ASSERT_TRUE(args) << args.error();
  EXPECT_THAT(args.value().positional, ElementsAre("image.png"));
}

TEST(ParseArgs, OptionWithSeparateValue) {
  const auto args = parse({"--out", "dir/x", "--seed", "7"});
  ASSERT_TRUE(args) << args.error();
  EXPECT_EQ(args.value().get("out"), "dir/x");
  EXPECT_EQ(args.value().get("seed"), "7");
  EXPECT_THAT(args.value().positional, IsEmpty());
  EXPECT_THAT(args.value().flags, IsEmpty());
}

TEST(ParseArgs, OptionWithEqualsValue) {
  const auto args = parse({"--out=dir/x", "--map=a=b", "--seed="});
  ASSERT_TRUE(args) << args.error();
  EXPECT_EQ(args.value().get("out"), "dir/x");
  EXPECT_EQ(args.value().get("map"), "a=b");  // only the first '=' separates
  ASSERT_EQ(args.value().options.count("seed"), 1U);
  EXPECT_EQ(args.value().get("seed", "fallback"), "");  // given, and empty
}

TEST(ParseArgs, SeparateValueIsTakenVerbatim) {
  // The word after an option is its value, even when it looks like a flag.
  const auto args = parse({"--out", "--verbose"});
  ASSERT_TRUE(args) << args.error();
  EXPECT_EQ(args.value().get("out"), "--verbose");
  EXPECT_FALSE(args.value().has("verbose"));
}

TEST(ParseArgs, LaterOptionOverridesEarlier) {
  const auto args = parse({"--seed", "1", "--seed=2"});
  ASSERT_TRUE(args) << args.error();
  EXPECT_EQ(args.value().get("seed"), "2");
}

TEST(ParseArgs, GetFallsBackWhenAbsent) {
  const auto args = parse({});
  ASSERT_TRUE(args) << args.error();
  EXPECT_EQ(args.value().get("out"), "");
  EXPECT_EQ(args.value().get("out", "out/segment"), "out/segment");
}

TEST(ParseArgs, Flags) {
  const auto args = parse({"--verbose"});
  ASSERT_TRUE(args) << args.error();
  EXPECT_TRUE(args.value().has("verbose"));
  EXPECT_FALSE(args.value().has("help"));
  EXPECT_FALSE(args.value().has("out"));
  EXPECT_THAT(args.value().options, IsEmpty());
}

TEST(ParseArgs, PositionalInterleavedWithOptionsKeepOrder) {
  const auto args = parse({"a.png", "--out", "d", "b.png", "--verbose", "-x", "c.png"});
  ASSERT_TRUE(args) << args.error();
  // A single dash is not an option prefix.
  EXPECT_THAT(args.value().positional, ElementsAre("a.png", "b.png", "-x", "c.png"));
  EXPECT_EQ(args.value().get("out"), "d");
  EXPECT_TRUE(args.value().has("verbose"));
}

TEST(ParseArgs, DoubleDashEndsOptions) {
  // The POSIX convention (Utility Syntax Guideline 10): "--" is not itself an
  // operand, and everything after it is positional, so files whose names begin
  // with "--" can be named.
  const auto args = parse({"a.png", "--", "--out", "--bogus", "b.png"});
  ASSERT_TRUE(args) << args.error();
  EXPECT_THAT(args.value().positional, ElementsAre("a.png", "--out", "--bogus", "b.png"));
  EXPECT_THAT(args.value().options, IsEmpty());
}

TEST(ParseArgs, UnknownOptionIsAnErrorNamingIt) {
  const auto args = parse({"--out", "d", "--ot", "x"});
  ASSERT_FALSE(args);
  EXPECT_EQ(args.error(), "unknown option --ot (see --help)");
}

TEST(ParseArgs, UnknownOptionWithValueNamesOnlyTheOption) {
  const auto args = parse({"--colour=green"});
  ASSERT_FALSE(args);
  EXPECT_EQ(args.error(), "unknown option --colour (see --help)");
}

TEST(ParseArgs, OptionNeedsAValue) {
  const auto args = parse({"a.png", "--out"});
  ASSERT_FALSE(args);
  EXPECT_EQ(args.error(), "--out needs a value");
}

TEST(ParseArgs, FlagGivenAValueIsAnError) {
  const auto args = parse({"--verbose=yes"});
  ASSERT_FALSE(args);
  EXPECT_EQ(args.error(), "--verbose takes no value");
  const auto help = parse({"--help="});
  ASSERT_FALSE(help);
  EXPECT_EQ(help.error(), "--help takes no value");
}

TEST(ParseArgs, HelpIsAlwaysAccepted) {
  const ArgSpec empty{};
  const auto args = parse({"--help"}, empty);
  ASSERT_TRUE(args) << args.error();
  EXPECT_TRUE(args.value().has("help"));
  // Even next to options the spec knows, and without their values being checked.
  const auto mixed = parse({"--seed", "x", "--help"});
  ASSERT_TRUE(mixed) << mixed.error();
  EXPECT_TRUE(mixed.value().has("help"));
  // But other unknown names stay errors when the spec is empty.
  const auto unknown = parse({"--verbose"}, empty);
  ASSERT_FALSE(unknown);
  EXPECT_THAT(unknown.error(), HasSubstr("--verbose"));
}

long long intOf(const std::string& text) {
  const auto args = parse({"--seed", text});
  EXPECT_TRUE(args) << args.error();
  const auto value = args.value().getInt("seed", -1);
  EXPECT_TRUE(value) << value.error();
  return value ? value.value() : -12345;
}

std::string intErrorOf(const std::string& text) {
  const auto args = parse({"--seed", text});
  EXPECT_TRUE(args) << args.error();
  const auto value = args.value().getInt("seed", -1);
  EXPECT_FALSE(value) << "'" << text << "' parsed as " << value.value();
  return value ? std::string() : value.error();
}

TEST(ArgsGetInt, ParsesIntegers) {
  EXPECT_EQ(intOf("12"), 12);
  EXPECT_EQ(intOf("0"), 0);
  EXPECT_EQ(intOf("-5"), -5);
  EXPECT_EQ(intOf("9223372036854775807"), 9223372036854775807LL);
}

TEST(ArgsGetInt, AbsentGivesFallback) {
  const auto args = parse({});
  ASSERT_TRUE(args) << args.error();
  const auto value = args.value().getInt("seed", 42);
  ASSERT_TRUE(value) << value.error();
  EXPECT_EQ(value.value(), 42);
}

TEST(ArgsGetInt, TrailingGarbageIsAnErrorNamingOptionAndText) {
  EXPECT_EQ(intErrorOf("12x"), "--seed: '12x' is not an integer");
}

TEST(ArgsGetInt, EmptyIsAnError) {
  EXPECT_EQ(intErrorOf(""), "--seed: '' is not an integer");
  // The same through --seed=, which gives an empty value rather than none.
  const auto args = parse({"--seed="});
  ASSERT_TRUE(args) << args.error();
  EXPECT_FALSE(args.value().getInt("seed", 3));
}

TEST(ArgsGetInt, LettersAreAnError) {
  EXPECT_EQ(intErrorOf("abc"), "--seed: 'abc' is not an integer");
  EXPECT_THAT(intErrorOf(" 5"), HasSubstr("' 5'"));
  EXPECT_THAT(intErrorOf("1.5"), HasSubstr("'1.5'"));
}

TEST(ArgsGetInt, OverflowIsAnError) {
  EXPECT_EQ(intErrorOf("9223372036854775808"), "--seed: '9223372036854775808' is not an integer");
  EXPECT_THAT(intErrorOf("-99999999999999999999"), HasSubstr("--seed"));
}

base::Expected<std::vector<double>> secondsOf(const std::string& text) {
  const auto args = parse({"--at", text}, ArgSpec{{"at"}, {}});
  EXPECT_TRUE(args) << args.error();
  return args.value().getSeconds("at");
}

TEST(ArgsGetSeconds, ParsesACommaSeparatedList) {
  const auto times = secondsOf("12.5,40,0");
  ASSERT_TRUE(times) << times.error();
  EXPECT_EQ(times.value(), (std::vector<double>{12.5, 40.0, 0.0}));
  const auto none = parse({}, ArgSpec{{"at"}, {}});
  ASSERT_TRUE(none) << none.error();
  const auto absent = none.value().getSeconds("at");
  ASSERT_TRUE(absent) << absent.error();
  EXPECT_TRUE(absent.value().empty());
}

TEST(ArgsGetSeconds, ABadItemIsAnErrorNamingOptionAndItem) {
  EXPECT_EQ(secondsOf("12,x5").error(), "--at: 'x5' is not a time in seconds (>= 0)");
  EXPECT_THAT(secondsOf("3,-1").error(), HasSubstr("'-1'"));
  EXPECT_THAT(secondsOf("1,,2").error(), HasSubstr("''"));
  EXPECT_THAT(secondsOf("inf").error(), HasSubstr("'inf'"));
  EXPECT_THAT(secondsOf("4s").error(), HasSubstr("'4s'"));
}

// The helpers every command shares: one behaviour for --help, bad options,
// ranges and the output directory.
TEST(CommandLine, HelpEndsTheCommandWithExitZeroAndABadOptionWithTwo) {
  const CommandLine cli("autochroma thing", "usage: autochroma thing\n");
  int code = -1;
  Argv help({"--help"});
  EXPECT_FALSE(cli.parse(help.argc(), help.argv(), kSpec, &code));
  EXPECT_EQ(code, 0);
  Argv bad({"--nope"});
  EXPECT_FALSE(cli.parse(bad.argc(), bad.argv(), kSpec, &code));
  EXPECT_EQ(code, 2);
  Argv good({"--out", "x"});
  const auto args = cli.parse(good.argc(), good.argv(), kSpec, &code);
  ASSERT_TRUE(args);
  EXPECT_EQ(args->get("out"), "x");
  EXPECT_EQ(cli.fail("boom", 7), 7);
}

TEST(CommandLine, IntegersOutsideTheirRangeNameTheOptionAndTheRange) {
  const CommandLine cli("autochroma thing", "");
  const auto args = parse({"--seed", "12"}).value();
  EXPECT_EQ(cli.intIn(args, "seed", 1, 0, 20).value(), 12);
  EXPECT_EQ(cli.intIn(args, "seed", 1, 13, 20).error(), "--seed must be 13..20");
  EXPECT_EQ(cli.intIn(args, "seed", 1, 13, std::numeric_limits<long long>::max()).error(),
            "--seed must be >= 13");
  EXPECT_EQ(cli.intIn(args, "absent", 5, 0, 9).value(), 5);
  const auto text = parse({"--seed", "1x"}).value();
  EXPECT_THAT(cli.intIn(text, "seed", 1, 0, 9).error(), HasSubstr("'1x' is not an integer"));
}

TEST(CommandLine, TheOutputDirectoryIsCreatedOrTheErrorNamesIt) {
  const CommandLine cli("autochroma thing", "");
  const std::string dir = ::testing::TempDir() + "cli-out-test/a/b";
  std::filesystem::remove_all(::testing::TempDir() + "cli-out-test");
  const auto made = cli.outDir(parse({"--out", dir}).value(), "unused");
  ASSERT_TRUE(made) << made.error();
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  // A file where a directory should be.
  const std::string file = ::testing::TempDir() + "cli-out-test/file";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
  }
  const auto blocked = cli.outDir(parse({"--out", file + "/sub"}).value(), "unused");
  ASSERT_FALSE(blocked);
  EXPECT_THAT(blocked.error(), HasSubstr(file));
  std::filesystem::remove_all(::testing::TempDir() + "cli-out-test");
}

}  // namespace
}  // namespace autochroma::app
