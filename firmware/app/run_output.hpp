// What a learning run leaves on any robot, simulated or real: the colour map
// (colormap.bin), each colour's model (models.textproto) and the map's
// slices as a picture. Judging the map is the simulator side's business.
#pragma once

#include <cstdint>
#include <functional>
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

class JsonWriter;
// One colour's outcome as fields of the object `json` is in: the keys every
// report.json (and the ground station's headless JSON) gives a colour.
void colorJsonFields(JsonWriter& json, const ColorOutcome& c);
// The firmware's own figures of a run, as fields of the object `json` is
// in: "interrupted", "peak_rss_kib" and "loop" (the work per cycle).
void firmwareJsonFields(JsonWriter& json, const RunResult& run);
// report.json where no simulator judges the map: the run, its colours and
// the firmware's figures.
// `extra` adds a backend's own fields at the end of the report's object.
std::string firmwareReportJson(const std::string& world, const std::string& policy, uint64_t seed,
                               const RunResult& run,
                               const std::function<void(JsonWriter&)>& extra = {});

// Atomically (temp file, fsync, rename).
base::Status writeText(const std::string& path, const std::string& text);

}  // namespace autochroma::app
