// The firmware built without the simulator (AUTOCHROMA_WITH_SIM=OFF, for
// packages): no backend until a robot description can name its devices
// (issue 24), so `run` says there is none and exits 2.
#include "app/commands.hpp"
#include "app/run_backend.hpp"

namespace autochroma::app {

std::span<RunBackend* const> builtInBackends() {
  return {};
}

std::span<const Command> backendCommands() {
  return {};
}

}  // namespace autochroma::app
