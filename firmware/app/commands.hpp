// The subcommands of the `autochroma` binary. Each returns a process exit code
// and prints one-line errors naming the file, option or field at fault.
#pragma once

namespace autochroma::app {

int visionDemoCommand(int argc, char** argv);
int segmentCommand(int argc, char** argv);
int renderCommand(int argc, char** argv);
int runCommand(int argc, char** argv);
int experimentCommand(int argc, char** argv);
int freespaceCommand(int argc, char** argv);

}  // namespace autochroma::app
