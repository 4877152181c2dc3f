// Algorithm 1 of seed 000 (planned autonomous colour learning) as a
// hierarchical state machine, one state for each of its steps:
//
//   Idle --Start--> Learning
//   Learning (history)
//     SelectColor      line 4   BestColorToLearn; none left -> Done
//     LearningColor    lines 5-23 for one colour; Time[Color] runs here (Tick)
//       SelectTarget   lines 5-6  BestTargetPose, RequiredMotion
//       Moving         line 7     until TargetRegionFound or the pose is reached
//       Searching      line 22    rotate in place until found or Ang_th
//       Relocalising   line 7's monitoring when no landmark is known: the
//                      pose from the world model's geometry before sampling
//       Modelling      lines 9-16
//         Collecting     line 9   samples over several frames at one pose
//         FitTest        line 10  Algorithm 2
//         LearnGaussian  lines 11-12
//         LearnHistogram lines 14-15
//       UpdatingMap    line 17
//       Validating     lines 18-19  Valid(), else RemoveFromMap and retry; a
//                      valid histogram goes on to the colour's next candidate
//                      (line 15 again: SelectTarget, and from Collecting
//                      straight to LearnHistogram), undone if not valid
//     NextColor        lines 24-26
//     Operating        after line 28, when the robot works on (issue 27):
//                      line 29's map is written on entry, and the run does
//                      not end. Inside Learning, so that pause, faults and
//                      resume treat the work as they treat learning.
//       Patrolling     walks the world's test points, localising with the
//                      learnt map while the map-health monitor watches it;
//                      a colour the light broke is relearnt from here
//                      (SelectColor again, the rest kept)
//   Paused, Fault      operator pause; HAL fault or lost camera; both resume
//                      Learning through its history
//   Done               line 29  write out the statistics and the map (a
//                      run that does not operate after learning)
//   Aborted            operator abort
//
// The driver posts Frame after each processed camera frame and Tick on every
// control cycle; Start, Pause, Resume, Abort and Relearn come from the
// operator, and HalFault, CameraLost and Recovered from the HAL front-ends.
// New states and events are appended, so that the ids an older ground
// station knows (HEARTBEAT.custom_mode) keep their meaning.
#pragma once

#include <span>

#include "color_learning/color_learning_context.hpp"
#include "hsm/machine.hpp"

namespace autochroma::color_learning {

enum State : hsm::StateId {
  kIdle,
  kLearning,
  kSelectColor,
  kLearningColor,
  kSelectTarget,
  kMoving,
  kSearching,
  kRelocalising,
  kModelling,
  kCollecting,
  kFitTest,
  kLearnGaussian,
  kLearnHistogram,
  kUpdatingMap,
  kValidating,
  kNextColor,
  kPaused,
  kFault,
  kDone,
  kAborted,
  kOperating,
  kPatrolling,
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
  kCameraLost,
  kRecovered,
  kRelearn,  // the operator's "relearn what the light broke" (after learning)
  kEventCount
};

using Machine = hsm::Machine<ColorLearningContext, 16>;

std::span<const hsm::StateDef<ColorLearningContext>> states();
std::span<const hsm::TransitionDef<ColorLearningContext>> transitions();
std::span<const char* const> eventNames();

}  // namespace autochroma::color_learning
