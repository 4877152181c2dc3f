// The firmware built without the simulator (AUTOCHROMA_WITH_SIM=OFF, for
// packages): the real robot of a description is its only backend.
#include "app/commands.hpp"
#include "app/robot_backend.hpp"
#include "app/run_backend.hpp"

namespace autochroma::app {

std::span<RunBackend* const> builtInBackends() {
  static RunBackend* const backends[] = {&robotRunBackend()};
  return backends;
}

std::span<const Command> backendCommands() {
  return {};
}

}  // namespace autochroma::app
