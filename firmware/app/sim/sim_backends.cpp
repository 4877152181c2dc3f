// The firmware built with the simulator (AUTOCHROMA_WITH_SIM=ON, the
// default): `run` runs on the simulated robot unless told otherwise.
#include "app/commands.hpp"
#include "app/robot_backend.hpp"
#include "app/run_backend.hpp"
#include "app/sim/freespace_drive_commands.hpp"
#include "app/sim/hil_run_backend.hpp"
#include "app/sim/sim_run_backend.hpp"

namespace autochroma::app {

std::span<RunBackend* const> builtInBackends() {
  static RunBackend* const backends[] = {&simRunBackend(), &hilRunBackend(), &robotRunBackend()};
  return backends;
}

std::span<const Command> backendCommands() {
  static const Command commands[] = {
      {"freespace",
       "learn free space in a bird-eye view from the laser (seed 001) on the\n"
       "                simulated wheeled robot in a maze, and score it",
       freespaceCommand},
      {"freespace-share",
       "the laser robot: learn free space and serve the model to camera-only\n"
       "                robots over a signed MAVLink link (issue 28)",
       freespaceShareCommand},
      {"freespace-drive",
       "drive a maze route by camera with a received model, by laser, or blind,\n"
       "                avoiding what the map calls obstacle (issue 28)",
       freespaceDriveCommand}};
  return commands;
}

}  // namespace autochroma::app
