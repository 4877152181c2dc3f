// What the dashboard shows of the robot's map health (issue 27), as text, so
// it is tested without a terminal: a heading (AUTO_RELEARN, relearnings), an
// alarm while any colour has failed or the light changed everywhere, and one
// row per colour (its state, share against its baseline, the divergence's
// p-value). dashboard_panes.cpp draws these lines.
#pragma once

#include <optional>
#include <string>

#include "telemetry.pb.h"

namespace autochroma::groundstation {

// "healthy", "suspect", "FAILED", "unknown": a failure reads at a glance.
const char* healthStateLabel(telemetry::MapHealth::State state);

// "Map health  auto relearn on  relearnings 2".
std::string mapHealthHeading(const telemetry::MapHealth& health);

// "ALARM: light changed everywhere; yellow, pink failed", "ALARM: yellow
// failed (share 0.42, baseline 0.91)"; nullopt while nothing is wrong.
std::optional<std::string> mapHealthAlarm(const telemetry::MapHealth& health);

// "pink       healthy  share 0.93 / 0.95  p 0.41" (n/a before a window).
std::string mapHealthRow(const telemetry::MapHealth::Color& color);

// Rows the pane wants: the heading, the alarm if any, one a colour.
int mapHealthLines(const telemetry::MapHealth& health);

}  // namespace autochroma::groundstation
