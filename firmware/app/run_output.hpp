// What a learning run leaves on any robot, simulated or real: the colour map
// (colormap.bin), each colour's model (models.textproto) and the map's
// slices as a picture. Judging the map is the simulator side's business.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "base/expected.hpp"
#include "models.pb.h"

namespace autochroma::app {

models::ColorModels modelsMessage(const std::string& world, const std::string& policy,
                                  uint64_t seed, const RunResult& run);

// Writes colormap.bin, models.textproto and colormap-slices.png into
// out_dir; returns their names.
base::Expected<std::vector<std::string>> writeRunOutputs(const std::string& out_dir,
                                                         const std::string& world,
                                                         const std::string& policy, uint64_t seed,
                                                         const RunResult& run);

// Atomically (temp file, fsync, rename).
base::Status writeText(const std::string& path, const std::string& text);

}  // namespace autochroma::app
