#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "app/commands.hpp"

namespace autochroma::app {
namespace {

std::string usage(const char* binary, const char* about, std::span<const Command> commands) {
  std::string text =
      std::string("usage: ") + binary + " <command> [options]\n\n" + about + "\n\ncommands:\n";
  for (const Command& c : commands) {
    char line[64];
    std::snprintf(line, sizeof line, "  %-13s ", c.name);
    text += line;
    text += c.summary;
    text += "\n";
  }
  return text + "\n'" + binary + " <command> --help' describes a command's options.\n";
}

}  // namespace

int dispatch(const char* binary, const char* about, std::span<const Command> commands, int argc,
             char** argv) {
  const std::string text = usage(binary, about, commands);
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fputs(text.c_str(), argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const Command& c : commands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    // Modules report failures as values; what still throws (a library's
    // bad_alloc, a logic error) ends the command with one line, not a core.
    try {
      return c.main(argc, argv);
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "%s %s: out of memory\n", binary, c.name);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s %s: internal error: %s\n", binary, c.name, e.what());
    } catch (...) {
      std::fprintf(stderr, "%s %s: internal error (unknown exception)\n", binary, c.name);
    }
    return 1;
  }
  std::fprintf(stderr, "%s: unknown command '%s'\n%s", binary, argv[1], text.c_str());
  return 2;
}

}  // namespace autochroma::app
