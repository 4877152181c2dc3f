// Where the data files a user names (worlds, planning configurations, robot
// descriptions) are, from any working directory: as given, then in the
// installed data directory, then beside the binary in a build tree. So
// `autochroma run --world worlds/lab.textproto` works from the repository,
// from an installed package and from anywhere else.
#pragma once

#include <string>
#include <vector>

namespace autochroma::app {

// The places a relative `path` is looked for, in order.
std::vector<std::string> dataSearchPath(const std::string& path);

// The first of them that exists; `path` itself when none does (and when it is
// absolute), so the caller's error names what the user typed.
std::string findDataFile(const std::string& path);

}  // namespace autochroma::app
