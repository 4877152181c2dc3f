// Experiments across machines (issue 29, item 5): the records a shard file
// carries read back bit for bit, so tables built from them are the tables
// built from the results in memory; malformed and mismatched shard files are
// refused with the file and line.
#include "app/sim/experiment_shard.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "app/sim/experiment_record.hpp"
#include "app/sim/experiment_row_plan.hpp"
#include "app/sim/experiment_row_record.hpp"
#include "app/sim/illumination_shard.hpp"
#include "app/sim/illumination_tables.hpp"

namespace autochroma::app {
namespace {

using ::testing::HasSubstr;

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

ExperimentRow oddRow(uint64_t seed) {
  ExperimentRow r;
  r.job.label = "lab";
  r.job.policy = learning::ModelPolicy::kAllHist;
  r.job.seed = seed;
  r.ok = seed % 2 == 1;
  r.error = r.ok ? "" : "tab\there, newline\nthere, a backslash \\ and =";
  r.finished = true;
  r.planning_success = seed % 3 == 0;
  r.accuracy = 1.0 / 3.0 + static_cast<double>(seed) * 1e-17;
  r.gt_accuracy = 0.1 + 0.2;  // 0.30000000000000004
  r.storage = 123456789;
  r.colors_learnt = 7;
  r.colors_total = 9;
  r.sim_time_s = std::nextafter(20.0, 21.0);
  r.wall_time_s = 4.9406564584124654e-324;  // the least denormal
  r.loc.ran = true;
  r.loc.x_cm = -0.0;
  r.loc.y_cm = 1e300;
  r.loc.theta_deg = std::numeric_limits<double>::max();
  r.baseline_loc.ran = false;
  r.lit = {{TestLight::kSame, 0.97123456789, 0.99}, {TestLight::kDimmerWarmer, 2.0 / 7.0, 1e-9}};
  return r;
}

TEST(ExperimentRecord, NumbersReadBackBitForBit) {
  for (double v : {0.0, -0.0, 0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 4.9406564584124654e-324,
                   std::numeric_limits<double>::max(), -123.456, 96.66666666666667,
                   std::numeric_limits<double>::infinity()}) {
    const auto back = parseExactNumber(exactNumber(v));
    ASSERT_TRUE(back) << exactNumber(v);
    EXPECT_TRUE(sameBits(back.value(), v)) << exactNumber(v);
  }
  EXPECT_FALSE(parseExactNumber(""));
  EXPECT_FALSE(parseExactNumber("1.5x"));
  EXPECT_FALSE(parseExactNumber(" 1"));
}

TEST(ExperimentRecord, ARowReadsBackBitForBitAndWritesTheSameLine) {
  for (uint64_t seed : {1u, 2u}) {
    const ExperimentRow row = oddRow(seed);
    const std::string line = rowRecord(row);
    EXPECT_EQ(line.find('\n'), std::string::npos) << "one record, one line";
    const auto back = parseRowRecord(line);
    ASSERT_TRUE(back) << back.error();
    const ExperimentRow& b = back.value();
    EXPECT_EQ(b.job.label, row.job.label);
    EXPECT_EQ(b.job.policy, row.job.policy);
    EXPECT_EQ(b.job.seed, row.job.seed);
    EXPECT_EQ(b.ok, row.ok);
    EXPECT_EQ(b.error, row.error);
    EXPECT_EQ(b.planning_success, row.planning_success);
    EXPECT_EQ(b.storage, row.storage);
    EXPECT_EQ(b.colors_learnt, row.colors_learnt);
    for (auto [x, y] : {std::pair{b.accuracy, row.accuracy},
                        {b.gt_accuracy, row.gt_accuracy},
                        {b.sim_time_s, row.sim_time_s},
                        {b.wall_time_s, row.wall_time_s},
                        {b.loc.x_cm, row.loc.x_cm},
                        {b.loc.y_cm, row.loc.y_cm},
                        {b.loc.theta_deg, row.loc.theta_deg}})
      EXPECT_TRUE(sameBits(x, y)) << exactNumber(x) << " " << exactNumber(y);
    EXPECT_FALSE(b.baseline_loc.ran);
    ASSERT_EQ(b.lit.size(), 2u);
    EXPECT_EQ(b.lit[1].light, TestLight::kDimmerWarmer);
    EXPECT_TRUE(sameBits(b.lit[1].accuracy, 2.0 / 7.0));
    EXPECT_EQ(rowRecord(b), line);
  }
}

TEST(ExperimentRecord, NameListsReadBackWithEmptyItemsKept) {
  EXPECT_TRUE(splitCommas("").empty());
  EXPECT_EQ(splitCommas("lab"), std::vector<std::string>{"lab"});
  const std::vector<std::string> names{"lab", "", "corridor1"};
  EXPECT_EQ(joinCommas(names), "lab,,corridor1");
  EXPECT_EQ(splitCommas(joinCommas(names)), names);
  EXPECT_EQ(joinCommas({}), "");
}

TEST(ExperimentRecord, ABadFieldIsNamed) {
  const std::string line = rowRecord(oddRow(1));
  std::string bad = line;
  bad.replace(bad.find("accuracy="), 9, "accurracy=");
  EXPECT_THAT(parseRowRecord(bad).error(), HasSubstr("field 'accuracy' expected"));
  bad = line;
  bad.replace(bad.find("storage=") + 8, 1, "x");
  EXPECT_THAT(parseRowRecord(bad).error(), HasSubstr("field 'storage'"));
  EXPECT_THAT(parseRowRecord(line + "\textra=1").error(), HasSubstr("unexpected field 'extra=1'"));
  EXPECT_THAT(parseRowRecord(line.substr(0, line.find("\tlights="))).error(),
              HasSubstr("field 'lights' missing"));
  bad = line;
  bad.replace(bad.find("model=allhist"), 13, "model=gauss");
  EXPECT_THAT(parseRowRecord(bad).error(), HasSubstr("field 'model'"));
}

TEST(ExperimentRecord, ListsReadBackAndABadItemIsNamed) {
  RecordWriter w;
  w.numbers("none", {}).numbers("xs", {0.1, -2.5e-300}).integers("ns", {3, -4});
  RecordReader r(w.line());
  EXPECT_TRUE(r.numbers("none").value().empty());
  const std::vector<double> xs = r.numbers("xs").value();
  ASSERT_EQ(xs.size(), 2u);
  EXPECT_TRUE(sameBits(xs[1], -2.5e-300));
  EXPECT_EQ(r.integers("ns").value(), (std::vector<int>{3, -4}));
  EXPECT_TRUE(r.finish());
  EXPECT_THAT(RecordReader("xs=1,,2").numbers("xs").error(), HasSubstr("field 'xs', item 2"));
  EXPECT_THAT(RecordReader("xs=1,").numbers("xs").error(), HasSubstr("a comma at the end"));
  EXPECT_THAT(RecordReader("ns=1,2.5").integers("ns").error(), HasSubstr("item 2: '2.5'"));
}

// The tables from the rows in memory and from their records read back.
TEST(ExperimentRecord, TablesFromReadBackRecordsAreByteIdentical) {
  ExperimentSetup setup;
  setup.trials = 3;
  setup.only_worlds = {"lab"};
  setup.models = {"allhist"};
  const auto plan = rowPlan("table1", setup, false);
  ASSERT_TRUE(plan) << plan.error();
  std::vector<ExperimentRow> rows, back;
  for (uint64_t s = 1; s <= 3; ++s) {
    rows.push_back(oddRow(s));
    back.push_back(parseRowRecord(rowRecord(rows.back())).value());
  }
  const ExperimentOutputs a = rowOutputs(plan.value(), rows);
  const ExperimentOutputs b = rowOutputs(plan.value(), back);
  ASSERT_EQ(a.tables.size(), 3u);
  for (size_t i = 0; i < a.tables.size(); ++i) {
    EXPECT_EQ(a.tables[i].first, b.tables[i].first);
    EXPECT_EQ(a.tables[i].second, b.tables[i].second) << a.tables[i].first;
  }
  EXPECT_EQ(a.timings, b.timings);
  EXPECT_EQ(a.timings.first, "table1-timings.csv");
}

TEST(ExperimentShard, ShardsPartitionThePlan) {
  EXPECT_FALSE(parseShardSpec("0/3"));
  EXPECT_FALSE(parseShardSpec("4/3"));
  EXPECT_FALSE(parseShardSpec("3"));
  EXPECT_FALSE(parseShardSpec("a/b"));
  EXPECT_FALSE(parseShardSpec("1/3x"));
  ASSERT_TRUE(parseShardSpec("2/3"));
  EXPECT_EQ(parseShardSpec("2/3").value().index, 2);
  for (size_t t = 0; t < 10; ++t) {
    int in = 0;
    for (int i = 1; i <= 3; ++i)
      in += inShard(t, {i, 3}) ? 1 : 0;
    EXPECT_EQ(in, 1) << t;
  }
  EXPECT_EQ(shardFileName("table1", {2, 3}), "table1.shard-2-of-3.txt");
}

TEST(ExperimentShard, ThePlanReadsBackFromTheSettings) {
  ExperimentSetup setup;
  setup.trials = 4;
  setup.max_sim_time_s = 20.5;
  setup.variants = {"blur", "all_off"};
  const auto plan = rowPlan("camera-ablation", setup, false);
  ASSERT_TRUE(plan) << plan.error();
  std::vector<ShardSetting> settings;
  int line = 3;
  for (const auto& [k, v] : rowPlanSettings(plan.value()))
    settings.push_back({k, v, "a.txt", line++});
  const auto back = rowPlanFromSettings("camera-ablation", settings);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back.value().worlds, plan.value().worlds);
  EXPECT_EQ(back.value().variants, (std::vector<std::string>{"all_off", "blur"}));
  EXPECT_EQ(back.value().max_sim_time_s, 20.5);
  EXPECT_EQ(rowJobs(back.value(), "w").size(), 3u * 2u * 4u);
  settings[1].value = "twenty";
  EXPECT_THAT(rowPlanFromSettings("camera-ablation", settings).error(),
              HasSubstr("a.txt:4: max-time-s"));
}

// A two-shard run of five trials, as text.
std::string shardText(int index, const std::vector<size_t>& trials, const std::string& max_time) {
  std::vector<std::pair<size_t, std::string>> records;
  for (size_t t : trials)
    records.emplace_back(t, "x=" + std::to_string(t));
  return shardFileText("table1", {{"trials", "5"}, {"max-time-s", max_time}}, {index, 2}, 5,
                       records);
}

base::Expected<ShardFile> parse(const std::string& path, const std::string& text) {
  return parseShardFile(path, text);
}

TEST(ExperimentShard, TwoShardsMergeInTrialOrder) {
  const auto a = parse("a", shardText(1, {0, 2, 4}, "20"));
  const auto b = parse("b", shardText(2, {1, 3}, "20"));
  ASSERT_TRUE(a) << a.error();
  ASSERT_TRUE(b) << b.error();
  const auto merged = mergeShards({b.value(), a.value()});
  ASSERT_TRUE(merged) << merged.error();
  ASSERT_EQ(merged.value().records.size(), 5u);
  for (size_t t = 0; t < 5; ++t)
    EXPECT_EQ(merged.value().records[t].fields, "x=" + std::to_string(t));
  EXPECT_EQ(merged.value().records[1].path, "b");
  EXPECT_EQ(merged.value().records[1].line, 8);
  EXPECT_EQ(merged.value().settings.size(), 2u);
}

TEST(ExperimentShard, AMalformedFileIsRefusedWithItsLine) {
  const std::string good = shardText(1, {0, 2, 4}, "20");
  const auto error = [](const std::string& text) {
    const auto f = parseShardFile("s.txt", text);
    return f ? std::string("parsed") : f.error();
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_THAT(error("hello\n"), HasSubstr("s.txt:1: not an experiment shard file"));
  EXPECT_THAT(error(replaced("shard 1", "shard 2")), HasSubstr("s.txt:1: format version '2'"));
  EXPECT_THAT(error(replaced("shard 1/2", "shard 3/2")), HasSubstr("s.txt:5: shard '3/2'"));
  EXPECT_THAT(error(replaced("\ntrials 5", "\ntrials five")), HasSubstr("s.txt:6: trials:"));
  EXPECT_THAT(error(replaced("shard 1/2\n", "")), HasSubstr("s.txt:5: 'shard' expected"));
  EXPECT_THAT(error(replaced("trial=2\t", "trial=0\t")),
              HasSubstr("s.txt:9: trial 0 again (also line 8)"));
  EXPECT_THAT(error(replaced("trial=2\t", "trial=1\t")),
              HasSubstr("s.txt:9: trial 1 does not belong to shard 1/2"));
  EXPECT_THAT(error(replaced("trial=4\t", "trial=6\t")),
              HasSubstr("s.txt:10: trial 6 is past the plan's 5 trials"));
  EXPECT_THAT(error(replaced("trial=2\tx=2\n", "")), HasSubstr("s.txt:10: the records end"));
  EXPECT_THAT(error(replaced("records 3", "records 2")), HasSubstr("s.txt:10: 'end' expected"));
  EXPECT_THAT(error(good.substr(0, good.size() - 4)), HasSubstr("truncated"));
  EXPECT_THAT(error(good + "more\n"), HasSubstr("s.txt:12: text after 'end'"));
  EXPECT_THAT(error(replaced("records 3", "records 2").replace(good.find("trial=4"), 16, "end\n")),
              HasSubstr("s.txt:7: trial 4 of shard 1/2 has no record"));
  EXPECT_THAT(
      error(replaced("setting max-time-s 20\n", "setting max-time-s 20\nsetting max-time-s 30\n")),
      HasSubstr("s.txt:5: setting 'max-time-s' again (also line 4)"));
}

TEST(ExperimentShard, ShardsThatDoNotBelongTogetherAreRefused) {
  const ShardFile a = parse("a", shardText(1, {0, 2, 4}, "20")).value();
  const ShardFile b = parse("b", shardText(2, {1, 3}, "20")).value();
  const auto error = [](const std::vector<ShardFile>& files) {
    const auto m = mergeShards(files);
    return m ? std::string("merged") : m.error();
  };
  EXPECT_THAT(error({a}), HasSubstr("shard 2/2 of table1 is missing; merging shards 1 (a)"));
  EXPECT_THAT(error({a, b, a}), HasSubstr("a:5: shard 1/2 again (also a:5)"));
  const ShardFile other = parse("c", shardText(2, {1, 3}, "30")).value();
  EXPECT_THAT(error({a, other}),
              HasSubstr("c:4: setting 'max-time-s 30' differs from a:4: 'max-time-s 20'"));
  ShardFile table2 = b;
  table2.experiment = "table2";
  EXPECT_THAT(error({a, table2}), HasSubstr("b:2: experiment table2, but a is table1"));
  const ShardFile thirds =
      parse("d", shardFileText("table1", {{"trials", "5"}, {"max-time-s", "20"}}, {2, 3}, 5,
                               {{1, ""}, {4, ""}}))
          .value();
  EXPECT_THAT(error({a, thirds}), HasSubstr("d:5: shard 2/3, but a:5: shard 1/2"));
  ShardFile fewer = b;
  fewer.settings.pop_back();
  EXPECT_THAT(error({a, fewer}), HasSubstr("a:4: setting 'max-time-s' is not in b"));
  EXPECT_EQ(error({a, b}), "merged");
}

IlluminationTrial oddIlluminationTrial(bool changing) {
  IlluminationTrial t;
  t.job.label = changing ? "lab-dusk" : "lab";
  t.job.seed = 2;
  t.job.changing = changing;
  t.ok = true;
  t.colors = {"orange", "pale blue"};
  t.learning_done_s = 123.456789;
  t.change_s = changing ? 153.456789 : -1.0;
  t.change_end_s = changing ? 273.456789 : -1.0;
  t.end_s = 500.1;
  for (int i = 0; i < 50; ++i)
    t.accuracy.push_back({124.0 + 2 * i, 0.99 - i / 97.0, 0.98 - i / 31.0});
  t.gt_before = 1.0 / 3.0;
  t.gt_after = 0.1 + 0.2;
  t.recall_before = {0.9, 1.0 / 7.0};
  t.recall_after = {0.5, 2.0 / 9.0};
  t.failures = {{160.5, 1}, {170.25, 0}};
  t.global_changes = {158.0};
  t.relearnings = {{175.0, {0, 1}, true, false}, {300.0, {}, false, true}};
  for (int i = 0; i < 30; ++i)
    t.pose_error.push_back({124.0 + i, 0.01 * i + 1e-17});
  t.wall_s = 31.4159;
  return t;
}

TEST(IlluminationRecord, ATrialReadsBackBitForBitAndTheTablesMatch) {
  std::vector<IlluminationTrial> changing, constant, changing_back, constant_back;
  for (const bool c : {true, false}) {
    const IlluminationTrial t = oddIlluminationTrial(c);
    const std::string line = illuminationRecord(t);
    const auto back = parseIlluminationRecord(line);
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(illuminationRecord(back.value()), line);
    const IlluminationTrial& b = back.value();
    ASSERT_EQ(b.accuracy.size(), t.accuracy.size());
    EXPECT_TRUE(sameBits(b.accuracy[17].frozen, t.accuracy[17].frozen));
    EXPECT_EQ(b.colors, t.colors);
    ASSERT_EQ(b.relearnings.size(), 2u);
    EXPECT_EQ(b.relearnings[0].colors, (std::vector<int>{0, 1}));
    EXPECT_TRUE(b.relearnings[1].colors.empty());
    EXPECT_TRUE(b.relearnings[1].retry);
    EXPECT_TRUE(sameBits(b.pose_error[29].error_m, t.pose_error[29].error_m));
    (c ? changing : constant).push_back(t);
    (c ? changing_back : constant_back).push_back(back.value());
  }
  const ExperimentTables a = illuminationTables(changing, constant);
  const ExperimentTables b = illuminationTables(changing_back, constant_back);
  EXPECT_EQ(a.markdown, b.markdown);
  EXPECT_EQ(a.csv, b.csv);
  std::string bad = illuminationRecord(oddIlluminationTrial(true));
  bad.replace(bad.find("accuracy_frozen=") + 16, 0, "x");
  EXPECT_THAT(parseIlluminationRecord(bad).error(), HasSubstr("field 'accuracy_frozen', item 1"));
}

TEST(IlluminationRecord, ThePlanReadsBackFromTheSettings) {
  ExperimentSetup setup;
  setup.trials = 2;
  setup.only_worlds = {"lab", "lab-warm"};
  setup.watch_s = 20;
  const auto plan = illuminationPlan(setup, false);
  ASSERT_TRUE(plan) << plan.error();
  std::vector<ShardSetting> settings;
  for (const auto& [k, v] : illuminationSettings(plan.value()))
    settings.push_back({k, v, "i.txt", 3 + static_cast<int>(settings.size())});
  const auto back = illuminationPlanFromSettings(settings);
  ASSERT_TRUE(back) << back.error();
  const std::vector<IlluminationJob> jobs = illuminationJobs(back.value(), "w");
  ASSERT_EQ(jobs.size(), 4u);
  EXPECT_EQ(jobs[0].label, "lab-warm");
  EXPECT_TRUE(jobs[1].changing);
  EXPECT_EQ(jobs[2].label, "lab");
  EXPECT_FALSE(jobs[3].changing);
  EXPECT_EQ(jobs[0].watch_s, 20.0);
  EXPECT_EQ(jobs[3].constant_watch_s, IlluminationJob{}.constant_watch_s);
  settings[1].value = "lab-warm,lab-foggy";
  EXPECT_THAT(illuminationPlanFromSettings(settings).error(),
              HasSubstr("i.txt:4: schedules: 'lab-foggy' is no schedule"));
  EXPECT_FALSE(illuminationPlan(
      [] {
        ExperimentSetup s;
        s.only_worlds = {"mars"};
        return s;
      }(),
      false));
}

}  // namespace
}  // namespace autochroma::app
