// The parameter screen: every parameter the firmware defines, with the value
// the vehicle last reported, its unit and range; Enter edits the selected one,
// the value is range-checked here and then sent, and the vehicle's answer
// (accepted, or refused with the value in force) is shown.
#pragma once

#include <string>

#include "groundstation/canvas.hpp"
#include "groundstation/session.hpp"

namespace autochroma::groundstation {

class ParamScreen {
 public:
  // Asks the vehicle for its list.
  void open(Session& session);
  // Returns false when the screen is left (Esc, P or q).
  bool key(int key, Session& session);
  void draw(Canvas& canvas, Session& session);

 private:
  int selected_ = 0;
  bool editing_ = false;
  std::string input_;
  std::string message_;
};

}  // namespace autochroma::groundstation
