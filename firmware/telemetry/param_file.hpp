// Parameters on disk: a text file of NAME=VALUE lines (blank lines and lines
// starting with '#' are ignored), written atomically so a crash mid-save
// leaves the old file, and reloaded on start. Loading is all or nothing: every
// line is checked first, and an error names file:line and what is wrong.
#pragma once

#include <string>

#include "telemetry/param_table.hpp"
#include "util/expected.hpp"

namespace autochroma::telemetry {

std::string formatParamFile(const ParamTable& table);
util::Status saveParamFile(const ParamTable& table, const std::string& path);

// `source` names the text in errors (the path).
util::Status applyParamText(ParamTable& table, const std::string& text, const std::string& source);
util::Status loadParamFile(ParamTable& table, const std::string& path);

}  // namespace autochroma::telemetry
