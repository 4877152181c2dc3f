// The panes of the main screen, each drawn into a rectangle of the canvas
// from the vehicle state alone.
#pragma once

#include "groundstation/canvas.hpp"
#include "groundstation/session.hpp"

namespace autochroma::groundstation {

struct Rect {
  int y = 0, x = 0, h = 0, w = 0;
};

// Time since the last frame, for "last heard" and the LINK LOST banner.
double secondsSince(const VehicleState& state, int64_t now_us);

void drawHeader(Canvas& c, Session& s, Rect r);
void drawStateLine(Canvas& c, const VehicleState& v, int64_t now_us, Rect r);
void drawColors(Canvas& c, const VehicleState& v, int selected, Rect r);
// Only while the robot reports map health (after learning).
void drawMapHealth(Canvas& c, const VehicleState& v, Rect r);
void drawTransitions(Canvas& c, const VehicleState& v, Rect r);
void drawPose(Canvas& c, const VehicleState& v, Rect r);
// The fleet: one row per vehicle (sysid, state, colours learnt, link), the
// selected one marked; its height is vehicleListLines().
int vehicleListLines(const Session& s);
void drawVehicles(Canvas& c, Session& s, Rect r);
void drawLinkHealth(Canvas& c, const VehicleState& v, int64_t now_us, Rect r);
void drawPictures(Canvas& c, const VehicleState& v, Rect r);
void drawLog(Canvas& c, const VehicleState& v, Rect r);
void drawCommandLine(Canvas& c, Session& s, const std::string& notice, Rect r);

}  // namespace autochroma::groundstation
