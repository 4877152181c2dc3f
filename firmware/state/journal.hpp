// The journal of validated colours: which world (and model policy) the state
// belongs to, and one entry per colour validated (or forgotten at an
// operator's relearn), in order. The newest entry of a colour says what the
// robot knows of it, and names the model file it was saved with.
//
//   offset   size  field
//   0        8     magic "ACSTJRNL"
//   8        2     format version (kJournalVersion)
//   10       2     identity length I (at most kMaxIdentityBytes)
//   12       4     entry count E
//   16       I     identity: world name, model policy (each a 1-byte length
//                  and the bytes), colour count N (1 byte), N colour names
//                  (each a 1-byte length and the bytes)
//   16+I     4     CRC-32 (IEEE) of bytes 0 .. 15+I
//   20+I     84*E  entries, each:
//     +0     4     sequence number, increasing through the file
//     +4     1     kind: 1 validated, 2 forgotten
//     +5     1     colour: index into the identity's names
//     +6     1     model: 0 none (forgotten), 1 Gaussian, 2 histogram
//     +7     1     reserved, 0
//     +8     4     model payload length (of its model file)
//     +12    4     model payload CRC-32 (of its model file)
//     +16    8     p-value of Algorithm 2 (IEEE-754 double; -1: no test)
//     +24    8     samples the model was learnt from
//     +32    4     attempts (models learnt)
//     +36    4     refinements
//     +40    8     learnt_at_s: the robot's clock at validation (double)
//     +48    24    the robot's believed pose then: x_m, y_m, theta_rad (doubles)
//     +72    8     wall clock at the save, Unix seconds
//     +80    4     CRC-32 of the entry's bytes +0 .. +79
//
// Why rewritten whole (atomically) rather than appended to: every file of
// the state directory then has one guarantee, old or new and never a mix, so
// a kill mid-save cannot leave a torn last entry to guess about, and the
// header's entry count can be trusted; the journal stays small (84 bytes a
// validation, a few dozen validations a run). Why a CRC per entry besides:
// storage damage to one entry is then found there and the others are still
// trusted (docs/state.md says which).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::state {

inline constexpr uint16_t kJournalVersion = 1;
inline constexpr size_t kJournalEntryBytes = 84;
inline constexpr size_t kMaxIdentityBytes = 4096;

// What a state belongs to: a state learnt in one world (or with another
// model policy) is never resumed in another.
struct WorldIdentity {
  std::string world;
  std::string policy;  // gausshist, allgauss, allhist
  std::vector<std::string> colors;

  bool operator==(const WorldIdentity&) const = default;
};
// "world 'lab', model gausshist, colours green,orange,..."
std::string describe(const WorldIdentity& identity);
// Why `identity` cannot be stored (a name of 256 bytes or more, too many
// colours, too long as a whole), or nothing.
std::string identityProblem(const WorldIdentity& identity);

enum class EntryKind : uint8_t { kValidated = 1, kForgotten = 2 };
enum class ModelKind : uint8_t { kNone = 0, kGaussian = 1, kHistogram = 2 };

struct JournalEntry {
  uint32_t sequence = 0;
  EntryKind kind = EntryKind::kValidated;
  uint8_t color = 0;
  ModelKind model = ModelKind::kNone;
  uint32_t model_bytes = 0;
  uint32_t model_crc = 0;
  double p_value = -1.0;
  uint64_t samples = 0;
  int32_t attempts = 0;
  int32_t refinements = 0;
  double learnt_at_s = -1.0;
  // Where the robot believed it stood when it saved the entry: a resumed run
  // plans its first colour from the last validation's (docs/state.md).
  double pose_x_m = 0.0;
  double pose_y_m = 0.0;
  double pose_theta_rad = 0.0;
  int64_t wall_unix_s = 0;

  bool operator==(const JournalEntry&) const = default;
};

struct Journal {
  WorldIdentity identity;
  std::vector<JournalEntry> entries;
};

// `journal.identity` must pass identityProblem() (asserted).
std::vector<uint8_t> serializeJournal(const Journal& journal);

struct ParsedJournal {
  Journal journal;  // the entries that passed every check, in file order
  // One line per entry that did not ("<source>: byte N: ..."), and for a
  // truncation or trailing bytes: what the caller reports and sets aside.
  std::vector<std::string> damage;
};
// Fails, naming the byte, when the header or the identity cannot be trusted
// (then no entry can be either). `source` names the data in messages.
base::Expected<ParsedJournal> parseJournal(std::span<const uint8_t> bytes,
                                           const std::string& source);

}  // namespace autochroma::state
