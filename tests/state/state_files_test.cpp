// The state directory's file formats, one at a time: the sealed envelope
// (models, parameters) and the journal. A round trip gives back what was
// written; every truncation, every flipped bit, a wrong magic and an unknown
// version is an error of one line naming the byte; nothing reads outside the
// bytes (the asan build checks).
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "base/crc32.hpp"
#include "state/journal.hpp"
#include "state/model_file.hpp"
#include "state/params_file.hpp"
#include "state/sealed_file.hpp"
#include "state_test_support.hpp"

namespace autochroma::state {
namespace {

using testing::labIdentity;

bool oneLineNamingAByte(const std::string& message, const std::string& source) {
  return message.find('\n') == std::string::npos && message.rfind(source + ": byte ", 0) == 0;
}

TEST(SealedFile, RoundTripsItsPayload) {
  const std::vector<uint8_t> payload = {1, 2, 3, 250, 0, 7};
  const auto bytes = seal("ACSTTEST", 3, payload);
  ASSERT_EQ(bytes.size(), kSealedHeaderBytes + payload.size());
  const auto back = unseal(bytes, "ACSTTEST", 3, "f");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(std::vector<uint8_t>(back.value().payload.begin(), back.value().payload.end()),
            payload);
  EXPECT_EQ(back.value().payload_crc, base::crc32(payload));
}

TEST(SealedFile, EveryTruncationAndEveryFlippedBitIsFoundAtAByte) {
  const std::vector<uint8_t> payload = {'a', 'b', 'c', 'd', 'e'};
  const auto bytes = seal("ACSTTEST", 1, payload);
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
    const auto parsed = unseal(cut, "ACSTTEST", 1, "f");
    ASSERT_FALSE(parsed) << "truncated to " << n;
    EXPECT_TRUE(oneLineNamingAByte(parsed.error(), "f")) << parsed.error();
    EXPECT_NE(parsed.error().find("truncated"), std::string::npos) << parsed.error();
  }
  for (size_t bit = 0; bit < bytes.size() * 8; ++bit) {
    std::vector<uint8_t> flipped = bytes;
    flipped[bit / 8] ^= static_cast<uint8_t>(1U << (bit % 8));
    const auto parsed = unseal(flipped, "ACSTTEST", 1, "f");
    ASSERT_FALSE(parsed) << "bit " << bit;
    EXPECT_TRUE(oneLineNamingAByte(parsed.error(), "f")) << parsed.error();
  }
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  const auto trailing = unseal(longer, "ACSTTEST", 1, "f");
  ASSERT_FALSE(trailing);
  EXPECT_EQ(trailing.error(), "f: byte 29: 1 trailing bytes after the payload");
}

TEST(SealedFile, AnotherKindOrVersionIsNamed) {
  const auto bytes = seal("ACSTTEST", 2, std::vector<uint8_t>{1});
  const auto magic = unseal(bytes, "ACSTMODL", 2, "m.bin");
  ASSERT_FALSE(magic);
  EXPECT_EQ(magic.error(),
            "m.bin: byte 0: bad magic \"ACSTTEST\" (expected \"ACSTMODL\"): not this kind of file");
  const auto version = unseal(bytes, "ACSTTEST", 1, "m.bin");
  ASSERT_FALSE(version);
  EXPECT_EQ(version.error(), "m.bin: byte 8: format version 2 is not supported (expected 1)");
}

TEST(ModelFile, RoundTripsAGaussianAndAHistogram) {
  for (const vision::ColorModel& model : {testing::greenGaussian(), testing::orangeHistogram()}) {
    vision::ColorModelFacts facts;
    facts.name = "green";
    facts.samples = 300;
    const ModelFileBytes file = serializeModelFile(model, facts);
    const auto back = parseModelFile(file.bytes, "g.bin");
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(back.value().name, "green");
    EXPECT_EQ(back.value().model.index(), model.index());
    EXPECT_EQ(back.value().payload_crc, file.payload_crc);
    EXPECT_EQ(back.value().payload_bytes, file.payload_bytes);
    // Saved again, the model read back is the same file: what the journal's
    // CRC is checked against does not drift across restarts.
    EXPECT_EQ(serializeModelFile(back.value().model, facts).bytes, file.bytes);
  }
}

TEST(ModelFile, APayloadThatIsNoModelIsAnErrorAtItsByte) {
  const std::string junk = "\xFF\xFF\xFF";
  const auto bytes = seal("ACSTMODL", kModelFileVersion,
                          {reinterpret_cast<const uint8_t*>(junk.data()), junk.size()});
  const auto parsed = parseModelFile(bytes, "x.bin");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error(), "x.bin: byte 24: the payload is not a models.ColorModel message");
}

TEST(ParamsFile, RoundTripsItsText) {
  const std::string text = "CL_TIME_S=20\nCL_ANG_TH=6.28\n";
  const auto back = parseParamsFile(serializeParamsFile(text), "p.bin");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back.value(), text);
}

Journal twoEntryJournal() {
  Journal j{labIdentity(), {}};
  JournalEntry a;
  a.sequence = 0;
  a.color = 1;
  a.model = ModelKind::kHistogram;
  a.model_bytes = 120;
  a.model_crc = 0xDEADBEEF;
  a.p_value = 0.01;
  a.samples = 400;
  a.attempts = 1;
  a.learnt_at_s = 9.5;
  a.pose_x_m = -1.25;
  a.pose_y_m = 0.5;
  a.pose_theta_rad = 3.0;
  a.wall_unix_s = 1700000000;
  JournalEntry b;
  b.sequence = 1;
  b.kind = EntryKind::kForgotten;
  b.color = 2;
  j.entries = {a, b};
  return j;
}

TEST(JournalFile, RoundTripsItsIdentityAndEntries) {
  const Journal j = twoEntryJournal();
  const auto bytes = serializeJournal(j);
  const size_t identity = (1 + 3) + (1 + 9) + 1 + (1 + 5) + (1 + 6) + (1 + 4);
  ASSERT_EQ(bytes.size(), 20 + identity + 2 * kJournalEntryBytes);
  const auto back = parseJournal(bytes, "j");
  ASSERT_TRUE(back) << back.error();
  EXPECT_TRUE(back.value().damage.empty());
  EXPECT_EQ(back.value().journal.identity, j.identity);
  EXPECT_EQ(back.value().journal.entries, j.entries);
}

// Cut anywhere, the journal either fails whole (the header is not all
// there) or keeps exactly the whole entries before the cut, and says so.
TEST(JournalFile, EveryTruncationIsFoundAndKeepsOnlyWholeEntries) {
  const Journal j = twoEntryJournal();
  const auto bytes = serializeJournal(j);
  const size_t entries_at = bytes.size() - 2 * kJournalEntryBytes;
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
    const auto parsed = parseJournal(cut, "j");
    if (n < entries_at) {
      ASSERT_FALSE(parsed) << "cut at " << n;
      EXPECT_TRUE(oneLineNamingAByte(parsed.error(), "j")) << parsed.error();
      continue;
    }
    ASSERT_TRUE(parsed) << "cut at " << n << ": " << parsed.error();
    const size_t whole = (n - entries_at) / kJournalEntryBytes;
    EXPECT_EQ(parsed.value().journal.entries.size(), whole) << "cut at " << n;
    ASSERT_EQ(parsed.value().damage.size(), 1U) << "cut at " << n;
    EXPECT_EQ(parsed.value().damage[0], "j: byte " + std::to_string(n) +
                                            ": truncated: the header counts 2 entries, the " +
                                            "file holds " + std::to_string(whole) + " whole ones");
  }
}

// A flipped bit in the header loses the journal; one in an entry loses
// that entry only, and the other is still trusted.
TEST(JournalFile, AFlippedBitLosesTheHeaderOrOneEntry) {
  const Journal j = twoEntryJournal();
  const auto bytes = serializeJournal(j);
  const size_t entries_at = bytes.size() - 2 * kJournalEntryBytes;
  for (size_t bit = 0; bit < bytes.size() * 8; ++bit) {
    std::vector<uint8_t> flipped = bytes;
    const size_t at = bit / 8;
    flipped[at] ^= static_cast<uint8_t>(1U << (bit % 8));
    const auto parsed = parseJournal(flipped, "j");
    if (at < entries_at) {
      ASSERT_FALSE(parsed) << "bit " << bit;
      EXPECT_TRUE(oneLineNamingAByte(parsed.error(), "j")) << parsed.error();
      continue;
    }
    ASSERT_TRUE(parsed) << "bit " << bit << ": " << parsed.error();
    const size_t entry = (at - entries_at) / kJournalEntryBytes;
    ASSERT_EQ(parsed.value().damage.size(), 1U);
    const std::string expected_start = "j: byte " +
                                       std::to_string(entries_at + entry * kJournalEntryBytes) +
                                       ": entry " + std::to_string(entry) + ": CRC-32 ";
    EXPECT_EQ(parsed.value().damage[0].rfind(expected_start, 0), 0U) << parsed.value().damage[0];
    ASSERT_EQ(parsed.value().journal.entries.size(), 1U);
    EXPECT_EQ(parsed.value().journal.entries[0], j.entries[1 - entry]);
  }
}

// Under a good CRC only a faulty writer puts them there; still not trusted,
// since a resumed run would plan from the pose.
TEST(JournalFile, AnEntryWithANumberThatIsNotFiniteOrAPValueOutOfRangeIsNotTrusted) {
  Journal j = twoEntryJournal();
  j.entries[0].pose_x_m = std::numeric_limits<double>::quiet_NaN();
  j.entries[1].p_value = 2.0;
  const auto parsed = parseJournal(serializeJournal(j), "j");
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_TRUE(parsed.value().journal.entries.empty());
  ASSERT_EQ(parsed.value().damage.size(), 2U);
  EXPECT_NE(parsed.value().damage[0].find("entry 0: a p-value, time or pose that is not a finite"),
            std::string::npos);
  EXPECT_NE(parsed.value().damage[1].find("entry 1: p-value 2.000000 outside -1..1"),
            std::string::npos);
}

TEST(JournalFile, AnotherVersionOrMagicIsNamed) {
  auto bytes = serializeJournal(twoEntryJournal());
  std::vector<uint8_t> model_magic = bytes;
  model_magic[4] = 'M';
  const auto magic = parseJournal(model_magic, "j");
  ASSERT_FALSE(magic);
  EXPECT_EQ(magic.error(),
            "j: byte 0: bad magic \"ACSTMRNL\" (expected \"ACSTJRNL\"): not a journal");
  // Version 2 under a header CRC that matches: a newer firmware's journal.
  bytes[8] = 2;
  const size_t crc_at = 16 + (bytes[10] | (bytes[11] << 8));
  const uint32_t crc = base::crc32(std::span<const uint8_t>(bytes).first(crc_at));
  for (size_t k = 0; k < 4; ++k)
    bytes[crc_at + k] = static_cast<uint8_t>(crc >> (8 * k));
  const auto version = parseJournal(bytes, "j");
  ASSERT_FALSE(version);
  EXPECT_EQ(version.error(), "j: byte 8: format version 2 is not supported (expected 1)");
}

TEST(JournalFile, AnIdentityTooLargeToStoreIsNamed) {
  WorldIdentity id = labIdentity();
  EXPECT_EQ(identityProblem(id), "");
  id.world = std::string(300, 'w');
  EXPECT_EQ(identityProblem(id), "the world name is over 255 bytes");
  id = labIdentity();
  id.colors.assign(256, "c");
  EXPECT_EQ(identityProblem(id), "more than 255 colours");
  EXPECT_EQ(describe(labIdentity()), "world 'lab', model gausshist, colours green,orange,pink");
}

}  // namespace
}  // namespace autochroma::state
