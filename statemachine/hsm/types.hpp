// The small vocabulary shared by the machine, its tables and its topology.
#pragma once

#include <cstdint>

namespace autochroma::hsm {

using StateId = uint16_t;
inline constexpr StateId kNoState = 0xFFFF;
inline constexpr int kMaxDepth = 8;  // nesting levels, root included
inline constexpr int kMaxTimers = 4;

enum class History : uint8_t { kNone, kShallow };

}  // namespace autochroma::hsm
