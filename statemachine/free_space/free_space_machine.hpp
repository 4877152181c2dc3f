// Seed 001's learning on the spot, as a machine on the HSM engine:
//
//   Idle --Start--> Learning
//   Learning (history)
//     Collecting   drive, integrate scans, keep omni frames (Tick, Frame)
//     Labelling    the laser labels the bird-eye views (section 2.1.2)
//     Training     histogram or GMM on the free pixels (sections 2.2.1-2.2.2)
//     Validating   precision, recall, F on held-out views (section 3.1);
//                  not good enough: collect more, while attempts are left
//     Publishing   stream the model, save it for camera-only robots
//   Paused, Fault  operator pause; HAL fault; both resume through history
//   Done, Failed   the report
//   Aborted        operator abort
//
// The driver posts Tick every control cycle, and Frame when an omni frame the
// robot asked for arrives (it asks only when one is due: frames are costly).
#pragma once

#include <span>

#include "free_space/free_space_context.hpp"
#include "hsm/machine.hpp"

namespace autochroma::free_space {

enum State : hsm::StateId {
  kIdle,
  kLearning,
  kCollecting,
  kLabelling,
  kTraining,
  kValidating,
  kPublishing,
  kPaused,
  kFault,
  kDone,
  kFailed,
  kAborted,
  kStateCount
};

enum EventKind : hsm::EventId {
  kStart,
  kPause,
  kResume,
  kAbort,
  kFrame,
  kTick,
  kHalFault,
  kRecovered,
  kEventCount
};

using Machine = hsm::Machine<FreeSpaceContext, 16>;

std::span<const hsm::StateDef<FreeSpaceContext>> states();
std::span<const hsm::TransitionDef<FreeSpaceContext>> transitions();
std::span<const char* const> eventNames();

}  // namespace autochroma::free_space
