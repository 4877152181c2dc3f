#include "state/journal.hpp"

#include <cassert>
#include <cmath>
#include <optional>
#include <string_view>

#include "base/crc32.hpp"
#include "state/byte_codec.hpp"

namespace autochroma::state {
namespace {

constexpr std::string_view kMagic = "ACSTJRNL";
constexpr size_t kFixedHeaderBytes = 16;  // magic, version, identity length, count
constexpr size_t kMaxNameBytes = 255;
constexpr size_t kMaxColors = 255;

std::string byteAt(const std::string& source, size_t offset) {
  return source + ": byte " + std::to_string(offset) + ": ";
}

void writeIdentity(ByteWriter& w, const WorldIdentity& id) {
  w.shortText(id.world);
  w.shortText(id.policy);
  w.u8(static_cast<uint8_t>(id.colors.size()));
  for (const std::string& c : id.colors)
    w.shortText(c);
}

// Reads the identity block [begin, end) of `bytes`; the block's CRC has
// passed, so a failure here means a faulty writer, still reported by byte.
base::Expected<WorldIdentity> readIdentity(std::span<const uint8_t> bytes, size_t begin, size_t end,
                                           const std::string& source) {
  size_t at = begin;
  auto text = [&]() -> std::optional<std::string> {
    if (at >= end || at + 1 + bytes[at] > end) return std::nullopt;
    std::string s(reinterpret_cast<const char*>(bytes.data() + at + 1), bytes[at]);
    at += 1 + bytes[at];
    return s;
  };
  WorldIdentity id;
  const size_t world_at = at;
  auto world = text();
  if (!world) return base::Error{byteAt(source, world_at) + "the world name overruns the identity"};
  id.world = *world;
  const size_t policy_at = at;
  auto policy = text();
  if (!policy) return base::Error{byteAt(source, policy_at) + "the policy overruns the identity"};
  id.policy = *policy;
  if (at >= end) return base::Error{byteAt(source, at) + "the colour count is missing"};
  const size_t count = bytes[at++];
  for (size_t i = 0; i < count; ++i) {
    const size_t name_at = at;
    auto name = text();
    if (!name)
      return base::Error{byteAt(source, name_at) + "colour " + std::to_string(i) +
                         "'s name overruns the identity"};
    id.colors.push_back(*name);
  }
  if (at != end)
    return base::Error{byteAt(source, at) + std::to_string(end - at) +
                       " unused bytes at the end of the identity"};
  return id;
}

void writeEntry(ByteWriter& w, const JournalEntry& e) {
  const size_t begin = w.size();
  w.u32(e.sequence);
  w.u8(static_cast<uint8_t>(e.kind));
  w.u8(e.color);
  w.u8(static_cast<uint8_t>(e.model));
  w.u8(0);
  w.u32(e.model_bytes);
  w.u32(e.model_crc);
  w.f64(e.p_value);
  w.u64(e.samples);
  w.i32(e.attempts);
  w.i32(e.refinements);
  w.f64(e.learnt_at_s);
  w.f64(e.pose_x_m);
  w.f64(e.pose_y_m);
  w.f64(e.pose_theta_rad);
  w.i64(e.wall_unix_s);
  w.u32(base::crc32(w.view().subspan(begin)));
}

// The entry at `at` (kJournalEntryBytes of it are there), or why it is not
// to be trusted.
base::Expected<JournalEntry> readEntry(std::span<const uint8_t> bytes, size_t at, size_t index,
                                       size_t colors, std::optional<uint32_t> previous,
                                       const std::string& source) {
  const auto entry = bytes.subspan(at, kJournalEntryBytes);
  const std::string where = byteAt(source, at) + "entry " + std::to_string(index) + ": ";
  const uint32_t crc = base::crc32(entry.first(kJournalEntryBytes - 4));
  if (getU32(entry, kJournalEntryBytes - 4) != crc)
    return base::Error{where + "CRC-32 " + hex32(getU32(entry, kJournalEntryBytes - 4)) +
                       " does not match " + hex32(crc) + ": the entry is damaged"};
  JournalEntry e;
  e.sequence = getU32(entry, 0);
  const uint8_t kind = entry[4];
  e.color = entry[5];
  const uint8_t model = entry[6];
  e.model_bytes = getU32(entry, 8);
  e.model_crc = getU32(entry, 12);
  e.p_value = getF64(entry, 16);
  e.samples = getU64(entry, 24);
  e.attempts = getI32(entry, 32);
  e.refinements = getI32(entry, 36);
  e.learnt_at_s = getF64(entry, 40);
  e.pose_x_m = getF64(entry, 48);
  e.pose_y_m = getF64(entry, 56);
  e.pose_theta_rad = getF64(entry, 64);
  e.wall_unix_s = getI64(entry, 72);
  // A good CRC over a bad field means a faulty writer; still not trusted.
  if (kind != 1 && kind != 2)
    return base::Error{where + "kind " + std::to_string(kind) + " is neither 1 nor 2"};
  e.kind = static_cast<EntryKind>(kind);
  if (e.color >= colors)
    return base::Error{where + "colour " + std::to_string(e.color) + " is not one of the " +
                       std::to_string(colors) + " of the identity"};
  const bool forgotten = e.kind == EntryKind::kForgotten;
  if (forgotten ? model != 0 : (model != 1 && model != 2))
    return base::Error{where + "model kind " + std::to_string(model) + " does not fit a " +
                       (forgotten ? "forgotten" : "validated") + " colour"};
  e.model = static_cast<ModelKind>(model);
  for (const double v : {e.p_value, e.learnt_at_s, e.pose_x_m, e.pose_y_m, e.pose_theta_rad})
    if (!std::isfinite(v))
      return base::Error{where + "a p-value, time or pose that is not a finite number"};
  if (e.p_value < -1.0 || e.p_value > 1.0)
    return base::Error{where + "p-value " + std::to_string(e.p_value) + " outside -1..1"};
  if (previous && e.sequence <= *previous)
    return base::Error{where + "sequence number " + std::to_string(e.sequence) +
                       " does not follow " + std::to_string(*previous)};
  return e;
}

}  // namespace

std::string describe(const WorldIdentity& identity) {
  std::string colors;
  for (const std::string& c : identity.colors)
    colors += (colors.empty() ? "" : ",") + c;
  return "world '" + identity.world + "', model " + identity.policy + ", colours " + colors;
}

std::string identityProblem(const WorldIdentity& identity) {
  if (identity.world.size() > kMaxNameBytes) return "the world name is over 255 bytes";
  if (identity.policy.size() > kMaxNameBytes) return "the policy name is over 255 bytes";
  if (identity.colors.size() > kMaxColors) return "more than 255 colours";
  size_t bytes = 3 + identity.world.size() + identity.policy.size();
  for (const std::string& c : identity.colors) {
    if (c.size() > kMaxNameBytes)
      return "colour name '" + c.substr(0, 20) + "...' is over 255 bytes";
    bytes += 1 + c.size();
  }
  if (bytes > kMaxIdentityBytes)
    return "the names take over " + std::to_string(kMaxIdentityBytes) + " bytes";
  return "";
}

std::vector<uint8_t> serializeJournal(const Journal& journal) {
  assert(identityProblem(journal.identity).empty());
  ByteWriter identity;
  writeIdentity(identity, journal.identity);
  ByteWriter w;
  w.text(kMagic);
  w.u16(kJournalVersion);
  w.u16(static_cast<uint16_t>(identity.size()));
  w.u32(static_cast<uint32_t>(journal.entries.size()));
  w.bytes(identity.view());
  w.u32(base::crc32(w.view()));
  for (const JournalEntry& e : journal.entries)
    writeEntry(w, e);
  return std::move(w).take();
}

base::Expected<ParsedJournal> parseJournal(std::span<const uint8_t> bytes,
                                           const std::string& source) {
  if (bytes.size() < kFixedHeaderBytes + 4)
    return base::Error{byteAt(source, bytes.size()) + "truncated: " + std::to_string(bytes.size()) +
                       " bytes, the header needs at least " +
                       std::to_string(kFixedHeaderBytes + 4)};
  if (std::string_view(reinterpret_cast<const char*>(bytes.data()), kMagic.size()) != kMagic)
    return base::Error{byteAt(source, 0) + "bad magic \"" + printable(bytes.first(kMagic.size())) +
                       "\" (expected \"" + std::string(kMagic) + "\"): not a journal"};
  const size_t identity_bytes = getU16(bytes, 10);
  const size_t crc_at = kFixedHeaderBytes + identity_bytes;
  if (identity_bytes > kMaxIdentityBytes || crc_at + 4 > bytes.size())
    return base::Error{byteAt(source, 10) + "identity length " + std::to_string(identity_bytes) +
                       " runs past the end of the file (" + std::to_string(bytes.size()) +
                       " bytes): truncated, or a damaged header"};
  const uint32_t header_crc = base::crc32(bytes.first(crc_at));
  if (getU32(bytes, crc_at) != header_crc)
    return base::Error{byteAt(source, crc_at) + "header CRC-32 " + hex32(getU32(bytes, crc_at)) +
                       " does not match " + hex32(header_crc) + ": the header is damaged"};
  if (getU16(bytes, 8) != kJournalVersion)
    return base::Error{byteAt(source, 8) + "format version " + std::to_string(getU16(bytes, 8)) +
                       " is not supported (expected " + std::to_string(kJournalVersion) + ")"};
  auto identity = readIdentity(bytes, kFixedHeaderBytes, crc_at, source);
  if (!identity) return base::Error{identity.error()};

  ParsedJournal parsed;
  parsed.journal.identity = std::move(identity).value();
  const size_t count = getU32(bytes, 12);
  const size_t entries_at = crc_at + 4;
  const size_t present = (bytes.size() - entries_at) / kJournalEntryBytes;
  std::optional<uint32_t> previous;
  for (size_t i = 0; i < count && i < present; ++i) {
    const size_t at = entries_at + i * kJournalEntryBytes;
    auto entry = readEntry(bytes, at, i, parsed.journal.identity.colors.size(), previous, source);
    if (!entry) {
      parsed.damage.push_back(entry.error());
      continue;
    }
    previous = entry.value().sequence;
    parsed.journal.entries.push_back(entry.value());
  }
  const size_t expected = entries_at + count * kJournalEntryBytes;
  if (bytes.size() < expected) {
    parsed.damage.push_back(byteAt(source, bytes.size()) + "truncated: the header counts " +
                            std::to_string(count) + " entries, the file holds " +
                            std::to_string(present) + " whole ones");
  } else if (bytes.size() > expected) {
    parsed.damage.push_back(byteAt(source, expected) + std::to_string(bytes.size() - expected) +
                            " trailing bytes after the last entry");
  }
  return parsed;
}

}  // namespace autochroma::state
