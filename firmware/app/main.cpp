// autochroma: the robot firmware's command line. One binary, subcommands,
// --help everywhere (ARCHITECTURE.md, "The command line").
#include <cstdio>
#include <cstring>
#include <string>

#include "app/commands.hpp"

namespace {

constexpr const char* kUsage = R"(usage: autochroma <command> [options]

commands:
  run           learn the colours of a world autonomously (Algorithm 1) in the
                simulator, and judge the map against ground truth
  freespace     learn free space in a bird-eye view from the laser (seed 001) in a
                maze, and score it
  experiment    reproduce the papers' tables: table1 (representations x worlds),
                table2 (planning configurations), freespace (seed 001)
  vision-demo   learn the nine field colours of a synthetic view with Algorithm 2,
                build the colour map, segment a second view and report accuracy
  segment       segment images with a saved colour map
  render        render the simulator's camera view of a world, with ground truth

'autochroma <command> --help' describes a command's options.
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  if (command == "vision-demo") return autochroma::app::visionDemoCommand(argc, argv);
  if (command == "segment") return autochroma::app::segmentCommand(argc, argv);
  if (command == "render") return autochroma::app::renderCommand(argc, argv);
  if (command == "run") return autochroma::app::runCommand(argc, argv);
  if (command == "experiment") return autochroma::app::experimentCommand(argc, argv);
  if (command == "freespace") return autochroma::app::freespaceCommand(argc, argv);
  std::fprintf(stderr, "autochroma: unknown command '%s'\n%s", command.c_str(), kUsage);
  return 2;
}
