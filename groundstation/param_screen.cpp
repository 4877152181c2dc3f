#define NCURSES_NOMACROS 1
#include "groundstation/param_screen.hpp"

#include <curses.h>

#include <cstdlib>

#include "groundstation/param_client.hpp"
#include "groundstation/text_layout.hpp"
#include "wire/param_spec.hpp"

namespace autochroma::groundstation {

void ParamScreen::open(Session& session) {
  editing_ = false;
  input_.clear();
  message_ = session.replay() ? "replay: parameters are read-only" : "";
  if (ParamClient* params = session.params()) {
    params->requestList();
  } else {
    message_ = "no vehicle yet";
  }
}

bool ParamScreen::key(int k, Session& session) {
  const auto& specs = firmwareParamSpecs();
  const int n = static_cast<int>(specs.size());
  if (editing_) {
    if (k == 27) {
      editing_ = false;
    } else if (k == '\n' || k == KEY_ENTER) {
      editing_ = false;
      char* end = nullptr;
      const double value = std::strtod(input_.c_str(), &end);
      const std::string& name = specs[static_cast<size_t>(selected_)].name;
      if (input_.empty() || *end != '\0') {
        message_ = "'" + input_ + "' is not a number";
      } else if (session.params() == nullptr) {
        message_ = "no vehicle yet";
      } else if (auto ok = session.params()->set(name, value, session.nowUs()); !ok) {
        message_ = "refused here: " + ok.error();
      } else {
        message_ = "PARAM_SET " + name + " sent";
      }
    } else if (k == KEY_BACKSPACE || k == 127 || k == 8) {
      if (!input_.empty()) input_.pop_back();
    } else if (k >= 32 && k < 127 && input_.size() < 24) {
      input_ += static_cast<char>(k);
    }
    return true;
  }
  switch (k) {
    case 27:
    case 'P':
    case 'q':
      return false;
    case KEY_UP:
      selected_ = (selected_ + n - 1) % n;
      break;
    case KEY_DOWN:
      selected_ = (selected_ + 1) % n;
      break;
    case 'R':
      if (session.params() == nullptr) break;
      session.params()->requestList();
      message_ = "PARAM_REQUEST_LIST sent";
      break;
    case '\n':
    case KEY_ENTER:
    case 'e':
      if (session.replay()) break;
      editing_ = true;
      input_.clear();
      break;
    default:
      break;
  }
  return true;
}

void ParamScreen::draw(Canvas& c, Session& session) {
  const VehicleState& v = session.state();
  const int w = c.width();
  c.fill(0, 0, w, Tone::kHeader);
  const std::string of = session.selected() != nullptr
                             ? format(" of vehicle %u", session.selected()->sysid())
                             : std::string();
  c.text(0, 0, " Parameters" + of + "  (up/down select, Enter edit, R reload, Esc back)", w,
         Tone::kHeader);
  c.text(1, 0, format("  %-16s %12s  %-7s %-21s %s", "name", "value", "unit", "range", "about"), w,
         Tone::kBold);
  const auto& specs = firmwareParamSpecs();
  const int rows = c.height() - 5;
  const int first = std::max(0, selected_ - rows + 1);
  for (int i = first; i < static_cast<int>(specs.size()) && i - first < rows; ++i) {
    const wire::ParamSpec& s = specs[static_cast<size_t>(i)];
    const auto got = v.params.find(s.name);
    // REAL32 values arrive as floats: show them at float precision.
    std::string value = "?";
    if (got != v.params.end()) {
      value = s.type == wire::ParamType::kInt32 ? wire::formatParamValue(s.type, got->second.value)
                                                : format("%.7g", got->second.value);
    }
    const std::string range =
        wire::formatParamValue(s.type, s.min) + ".." + wire::formatParamValue(s.type, s.max);
    c.text(2 + i - first, 0,
           format("%s %-16s %12s  %-7s %-21s %s", i == selected_ ? ">" : " ", s.name.c_str(),
                  value.c_str(), s.unit.c_str(), range.c_str(), s.description.c_str()),
           w, i == selected_ ? Tone::kSelected : Tone::kNormal);
  }
  const int y = c.height() - 3;
  if (editing_) {
    c.text(y, 0,
           "new value for " + specs[static_cast<size_t>(selected_)].name + ": " + input_ + "_", w,
           Tone::kBold);
  } else {
    c.text(y, 0, message_, w, Tone::kWarn);
  }
  if (const ParamClient* client = session.params(); client != nullptr && client->lastSet()) {
    const ParamSetRecord* set = &*client->lastSet();
    const Tone tone = set->phase == ParamSetRecord::Phase::kAccepted  ? Tone::kGood
                      : set->phase == ParamSetRecord::Phase::kPending ? Tone::kWarn
                                                                      : Tone::kBad;
    c.text(y + 1, 0,
           format("last set: %s = %g  ->  %s (vehicle has %g, %d tries)", set->name.c_str(),
                  set->requested, paramPhaseName(set->phase), set->in_force, set->attempts),
           w, tone);
  }
  c.text(y + 2, 0, format("%zu of %zu reported by the vehicle", v.params.size(), specs.size()), w,
         Tone::kDim);
}

}  // namespace autochroma::groundstation
