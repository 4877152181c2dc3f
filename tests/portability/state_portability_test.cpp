// A state directory written on one architecture opens on every other, with
// every model, record and pose bit for bit, and each architecture writes the
// same bytes: checked against the directories amd64, arm64 and armhf wrote
// (testdata/portability/ARCH/state/), whichever architecture runs this.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "golden_files.hpp"
#include "portable_samples.hpp"
#include "state/journal.hpp"
#include "state/model_file.hpp"
#include "state/state_directory.hpp"
#include "vision/color_map_file.hpp"

namespace autochroma::portability {
namespace {

namespace fs = std::filesystem;

// Doubles compared as their bits: "equal" must not hide a last-bit change.
uint64_t bits(double v) {
  return std::bit_cast<uint64_t>(v);
}

void expectSameModel(const vision::ColorModel& got, const vision::ColorModel& want) {
  ASSERT_EQ(got.index(), want.index());
  if (const auto* w = std::get_if<vision::GaussianModel>(&want)) {
    const auto& g = std::get<vision::GaussianModel>(got);
    EXPECT_EQ(g.count(), w->count());
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(bits(g.mean()[i]), bits(w->mean()[i])) << "mean " << i;
      EXPECT_EQ(bits(g.variance()[i]), bits(w->variance()[i])) << "variance " << i;
    }
  } else {
    const auto& g = std::get<vision::HistogramModel>(got);
    const auto& h = std::get<vision::HistogramModel>(want);
    EXPECT_EQ(g.bins(), h.bins());
    EXPECT_EQ(g.smoothing(), h.smoothing());
    EXPECT_EQ(g.total(), h.total());
    std::vector<vision::HistogramModel::Bin> got_bins, want_bins;
    g.forEachBin([&](const vision::HistogramModel::Bin& b) { got_bins.push_back(b); });
    h.forEachBin([&](const vision::HistogramModel::Bin& b) { want_bins.push_back(b); });
    EXPECT_EQ(got_bins, want_bins);
  }
}

void expectSameRecord(const learning::ColorRecord& got, const learning::ColorRecord& want) {
  EXPECT_EQ(bits(got.p_value), bits(want.p_value));
  EXPECT_EQ(got.samples, want.samples);
  EXPECT_EQ(got.attempts, want.attempts);
  EXPECT_EQ(got.refinements, want.refinements);
  EXPECT_EQ(bits(got.learnt_at_s), bits(want.learnt_at_s));
}

// Copies ARCH's golden state into `dir`: opening writes (the lock), and the
// checked-in files must stay as they are.
void copyGoldenState(const std::string& arch, const std::string& dir) {
  for (const std::string& file : kStateFiles) {
    fs::create_directories(fs::path(dir + "/" + file).parent_path());
    fs::copy_file(goldenPath(arch, "state/" + file), dir + "/" + file);
  }
}

TEST(StatePortability, WritesTheFilesEveryArchitectureWrote) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const auto written = writeSampleState(dir.path());
  ASSERT_TRUE(written) << written.error();
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir.path()))
    if (e.is_regular_file()) found.push_back(fs::relative(e.path(), dir.path()).string());
  std::sort(found.begin(), found.end());
  std::vector<std::string> expected = kStateFiles;
  expected.push_back("lock");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(found, expected);

  for (const std::string& arch : kArchitectures) {
    for (const std::string& file : kStateFiles) {
      const std::vector<uint8_t> golden = readBytes(goldenPath(arch, "state/" + file));
      ASSERT_FALSE(golden.empty()) << goldenPath(arch, "state/" + file) << " is missing";
      EXPECT_EQ(firstDifference(readBytes(dir.path() + "/" + file), golden), "")
          << file << " written here vs " << arch << "'s";
    }
  }
}

TEST(StatePortability, OpensTheStateEveryArchitectureWrote) {
  for (const std::string& arch : kArchitectures) {
    SCOPED_TRACE(arch);
    const TempDir dir;
    ASSERT_FALSE(dir.path().empty());
    copyGoldenState(arch, dir.path());
    state::RestoredState restored;
    auto opened = state::StateDirectory::open(dir.path(), sampleIdentity(), false, restored);
    ASSERT_TRUE(opened) << opened.error();
    EXPECT_TRUE(restored.notices.empty()) << restored.notices.front();
    EXPECT_EQ(restored.journal_entries, 4U);
    ASSERT_EQ(restored.colors.size(), 2U);
    EXPECT_EQ(restored.colors[0].color, 0);
    expectSameModel(restored.colors[0].model, greenGaussian());
    expectSameRecord(restored.colors[0].record, sampleRecord(256, 1, 5.5));
    EXPECT_EQ(restored.colors[1].color, 1);
    expectSameModel(restored.colors[1].model, orangeHistogram());
    expectSameRecord(restored.colors[1].record, sampleRecord(136057, 2, 9.25));
    EXPECT_EQ(restored.params_text, kParamsText);
    ASSERT_TRUE(restored.plan_from);  // pink's pose: the last validation
    EXPECT_EQ(bits(restored.plan_from->x_m), bits(kPinkPose.x_m));
    EXPECT_EQ(bits(restored.plan_from->y_m), bits(kPinkPose.y_m));
    EXPECT_EQ(bits(restored.plan_from->theta_rad), bits(kPinkPose.theta_rad));

    const auto& entries = opened.value()->journal().entries;
    ASSERT_EQ(entries.size(), 4U);
    EXPECT_EQ(entries[1].wall_unix_s, kWallClock + 1);
    EXPECT_EQ(bits(entries[1].pose_x_m), bits(kOrangePose.x_m));
    EXPECT_EQ(entries[3].kind, state::EntryKind::kForgotten);
  }
}

// colormap.bin is derived from the models (the firmware never restores from
// it), but a map that came out differently on another architecture would
// segment differently there: update()'s arithmetic is checked here too.
TEST(StatePortability, RebuildsFromRestoredModelsTheMapEveryArchitectureBuilt) {
  const std::vector<uint8_t> rebuilt = vision::serializeColorMap(mapFromModels());
  for (const std::string& arch : kArchitectures) {
    EXPECT_EQ(firstDifference(rebuilt, readBytes(goldenPath(arch, "state/colormap.bin"))), "")
        << "the map built here vs " << arch << "'s";
  }
}

// journal.hpp's offsets, least significant byte first; doubles as IEEE-754
// binary64 in the same byte order.
TEST(StatePortability, JournalFieldsAreLittleEndianAtTheirOffsets) {
  const std::vector<uint8_t> bytes = readBytes(goldenPath("amd64", "state/journal.bin"));
  ASSERT_GE(bytes.size(), 16U);
  auto field = [&](size_t at, size_t n) {
    return std::vector<uint8_t>(bytes.begin() + static_cast<ptrdiff_t>(at),
                                bytes.begin() + static_cast<ptrdiff_t>(at + n));
  };
  EXPECT_EQ(field(8, 2), (std::vector<uint8_t>{0x01, 0x00}));               // version
  EXPECT_EQ(field(12, 4), (std::vector<uint8_t>{0x04, 0x00, 0x00, 0x00}));  // 4 entries
  const size_t identity = bytes[10] | (bytes[11] << 8);
  const size_t entry0 = 16 + identity + 4;
  ASSERT_EQ(bytes.size(), entry0 + 4 * state::kJournalEntryBytes);
  const size_t entry1 = entry0 + state::kJournalEntryBytes;
  EXPECT_EQ(field(entry1, 4), (std::vector<uint8_t>{0x01, 0x00, 0x00, 0x00}));  // sequence 1
  // samples 136057 = 0x21379
  EXPECT_EQ(field(entry1 + 24, 8), (std::vector<uint8_t>{0x79, 0x13, 0x02, 0, 0, 0, 0, 0}));
  // p-value 0.1875 = 0x3FC8000000000000
  EXPECT_EQ(field(entry1 + 16, 8), (std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0xC8, 0x3F}));
  // x_m -2.125 = 0xC001000000000000
  EXPECT_EQ(field(entry1 + 48, 8), (std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0x01, 0xC0}));
  // wall clock 0x12345679
  EXPECT_EQ(field(entry1 + 72, 8), (std::vector<uint8_t>{0x79, 0x56, 0x34, 0x12, 0, 0, 0, 0}));
}

TEST(StatePortability, ParsesAtAnyAlignment) {
  const std::vector<uint8_t> journal = readBytes(goldenPath("amd64", "state/journal.bin"));
  const std::vector<uint8_t> model = readBytes(goldenPath("amd64", "state/models/green-0.bin"));
  for (size_t offset = 0; offset < 8; ++offset) {
    SCOPED_TRACE("offset " + std::to_string(offset));
    const Misaligned journal_copy(journal, offset);
    auto parsed = state::parseJournal({journal_copy.data(), journal_copy.size()}, "<misaligned>");
    ASSERT_TRUE(parsed) << parsed.error();
    EXPECT_TRUE(parsed.value().damage.empty());
    EXPECT_EQ(parsed.value().journal.identity, sampleIdentity());
    ASSERT_EQ(parsed.value().journal.entries.size(), 4U);
    EXPECT_EQ(bits(parsed.value().journal.entries[0].pose_theta_rad), bits(kGreenPose.theta_rad));

    const Misaligned model_copy(model, offset);
    auto green = state::parseModelFile({model_copy.data(), model_copy.size()}, "<misaligned>");
    ASSERT_TRUE(green) << green.error();
    EXPECT_EQ(green.value().name, "green");
    expectSameModel(green.value().model, greenGaussian());
  }
}

}  // namespace
}  // namespace autochroma::portability
