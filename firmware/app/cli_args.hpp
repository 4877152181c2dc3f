// Command-line arguments of one subcommand: --name value options, --flag
// switches and positional arguments. Unknown options are errors, so a typo
// never silently changes a run.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::app {

struct ArgSpec {
  std::set<std::string> options;  // take a value: --out DIR
  std::set<std::string> flags;    // take none: --help
};

struct Args {
  std::map<std::string, std::string> options;
  std::set<std::string> flags;
  std::vector<std::string> positional;

  bool has(const std::string& flag) const { return flags.count(flag) != 0; }
  std::string get(const std::string& option, const std::string& fallback = "") const;
  // Parses an integer option; the error names the option and the bad text.
  base::Expected<long long> getInt(const std::string& option, long long fallback) const;
  // Parses a comma-separated list of times in seconds, each >= 0 ("12.5,40");
  // absent or empty gives none. The error names the option and the bad item.
  base::Expected<std::vector<double>> getSeconds(const std::string& option) const;
};

// `argv[first]..argv[argc-1]`. "--help" is always accepted as a flag.
base::Expected<Args> parseArgs(int argc, char** argv, int first, const ArgSpec& spec);

}  // namespace autochroma::app
