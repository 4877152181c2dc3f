// Feeds arbitrary bytes to the state directory's parsers (docs/state.md): the
// journal, a colour's model file and the parameters. The sanitizers catch any
// read outside the input; on top of that every rejection and every damaged
// entry is one line naming the source, and the entries a journal keeps
// serialise to a journal that parses back to them with no damage.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "base/crc32.hpp"
#include "state/journal.hpp"
#include "state/model_file.hpp"
#include "state/params_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

using namespace autochroma;

const std::string kSource = "<memory>";

void expectOneLine(const std::string& message) {
  if (message.rfind(kSource + ": ", 0) != 0 || message.find('\n') != std::string::npos) {
    std::fprintf(stderr, "malformed error message: %s\n", message.c_str());
    std::abort();
  }
}

void checkJournal(std::span<const uint8_t> input) {
  const auto parsed = state::parseJournal(input, kSource);
  if (!parsed) return expectOneLine(parsed.error());
  for (const std::string& d : parsed.value().damage)
    expectOneLine(d);
  const state::Journal& kept = parsed.value().journal;
  if (!state::identityProblem(kept.identity).empty()) return;
  const auto again = state::parseJournal(state::serializeJournal(kept), kSource);
  if (!again || !again.value().damage.empty() || again.value().journal.entries != kept.entries ||
      !(again.value().journal.identity == kept.identity)) {
    std::fprintf(stderr, "the kept entries do not round trip\n");
    std::abort();
  }
}

void putU32(std::vector<uint8_t>& bytes, size_t at, uint32_t value) {
  for (size_t k = 0; k < 4; ++k)
    bytes[at + k] = static_cast<uint8_t>(value >> (8 * k));
}

// A random mutation almost never keeps a CRC valid; a copy with the header's
// and every whole entry's CRC recomputed explores what lies behind them.
std::vector<uint8_t> withJournalCrcsFixed(std::span<const uint8_t> input) {
  std::vector<uint8_t> fixed(input.begin(), input.end());
  if (fixed.size() < 20) return fixed;
  const size_t crc_at = 16 + (fixed[10] | (static_cast<size_t>(fixed[11]) << 8));
  if (crc_at + 4 > fixed.size()) return fixed;
  putU32(fixed, crc_at, base::crc32(std::span<const uint8_t>(fixed).first(crc_at)));
  for (size_t at = crc_at + 4; at + state::kJournalEntryBytes <= fixed.size();
       at += state::kJournalEntryBytes) {
    const auto entry = std::span<const uint8_t>(fixed).subspan(at, state::kJournalEntryBytes - 4);
    putU32(fixed, at + state::kJournalEntryBytes - 4, base::crc32(entry));
  }
  return fixed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  checkJournal(input);
  checkJournal(withJournalCrcsFixed(input));
  if (const auto model = state::parseModelFile(input, kSource); !model)
    expectOneLine(model.error());
  if (const auto params = state::parseParamsFile(input, kSource); !params)
    expectOneLine(params.error());
  return 0;
}
