// Issue 28's two commands on the simulated wheeled robot: the laser robot
// that learns and shares the free-space model over a signed link, and the
// robot that drives a route (by camera and a received model, by laser, or
// blind). Registered in sim_backends.cpp's list.
#pragma once

namespace autochroma::app {

int freespaceShareCommand(int argc, char** argv);
int freespaceDriveCommand(int argc, char** argv);
// `autochroma-lab experiment freespace-drive`.
struct ExperimentSetup;
int freespaceDriveExperiment(const ExperimentSetup& setup);

}  // namespace autochroma::app
