// The small vocabulary shared by the machine, its tables and its topology.
#pragma once

#include <cstdint>

namespace autochroma::hsm {

using StateId = uint16_t;
inline constexpr StateId kNoState = 0xFFFF;
// Nesting levels, root included: a top-level state is level 1, so a path from
// a top-level state down to a leaf holds at most kMaxDepth states.
inline constexpr int kMaxDepth = 8;
inline constexpr int kMaxTimers = 4;

enum class History : uint8_t { kNone, kShallow };

}  // namespace autochroma::hsm
