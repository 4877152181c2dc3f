// The full-screen ncurses console. It redraws at 10 Hz into curses' virtual
// screen (werase + draw + wnoutrefresh + doupdate: only changed cells reach
// the terminal, and nothing is cleared per frame, so nothing flickers), and
// lays itself out for the terminal's size, saying so below 80x24.
#pragma once

#include "groundstation/options.hpp"
#include "groundstation/session.hpp"

namespace autochroma::groundstation {

// Runs until 'q', a signal, or --exit-after; returns the exit status.
int runDashboard(Session& session, const Options& options, const hal::Clock& wall);

}  // namespace autochroma::groundstation
