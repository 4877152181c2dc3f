// Runs a program to its end for the flash test: its exit code (128 + the
// signal when one killed it) and its stdout and stderr as one text.
#pragma once

#include <sys/wait.h>

#include <string>
#include <vector>

#include "support/child_process.hpp"

namespace autochroma::flash_test {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

inline CommandResult runCommand(const std::vector<std::string>& argv) {
  testing::ChildProcess child(argv);
  if (!child.started()) return {-1, "could not start " + argv.at(0)};
  const int status = child.wait();
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return {code, child.output()};
}

}  // namespace autochroma::flash_test
