// The firmware built without the simulator (AUTOCHROMA_WITH_SIM=OFF, for
// packages): no backend yet until a robot's devices are described (issue 24).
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
