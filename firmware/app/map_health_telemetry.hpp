// The map-health monitor as telemetry (issue 27): the MapHealth message made
// from the monitor's report, and what the operator is told as that report
// changes. RunTelemetry calls MapHealthWatch once per control step; the watch
// says when to send MapHealth out of its 1 Hz rhythm and which STATUSTEXTs to
// raise, so the rules are tested here without a run.
//
//   - MapHealth: at most once a second while the report has colours, and at
//     once when a colour's state, global_change, AUTO_RELEARN or the count of
//     relearnings changes (one odd frame cannot flood the link: the monitor's
//     states have hysteresis).
//   - "map health: yellow failing (share 0.42, baseline 0.91)", WARNING, each
//     time a colour enters Failed, whether or not AUTO_RELEARN is on: with it
//     off, this is how the operator learns that a relearn is needed.
//   - "map health: the light changed everywhere (4 colours failing)", WARNING,
//     when global_change rises.
//   - "light changed: relearning pink, yellow" (or "light changed everywhere:
//     relearning all 6 colours", "operator asked: relearning ..."), WARNING
//     and an EventLog entry, when the context's relearning count goes up.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "color_learning/robot_context.hpp"
#include "learning/map_health.hpp"
#include "telemetry.pb.h"

namespace autochroma::app {

// The message for `report`; colour c is named names[c] ("colour c" past the end).
telemetry::MapHealth mapHealthMessage(const learning::MapHealthReport& report,
                                      std::span<const std::string> names, bool auto_relearn,
                                      int relearn_count);

// What a relearning queued, for the operator.
std::string relearningText(const color_learning::RobotContext::Relearning& relearning,
                           std::span<const std::string> names);

class MapHealthWatch {
 public:
  struct Step {
    bool send_now = false;                  // publish MapHealth now, whatever its rate
    std::vector<std::string> warnings;      // STATUSTEXTs (WARNING)
    std::optional<std::string> relearning;  // a STATUSTEXT (WARNING) and an event
  };

  // A run starts: nothing sent yet, relearnings counted from `relearn_count`.
  void reset(int relearn_count);
  Step update(const learning::MapHealthReport& report, bool auto_relearn, int relearn_count,
              const color_learning::RobotContext::Relearning& last,
              std::span<const std::string> names);

 private:
  std::vector<learning::ColorHealthState> states_;  // as last seen
  bool global_change_ = false;
  std::optional<bool> auto_relearn_;
  int relearn_count_ = 0;
};

}  // namespace autochroma::app
