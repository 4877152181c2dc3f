// Parameters on disk: a text file of NAME=VALUE lines (blank lines and lines
// starting with '#' are ignored), written atomically so a crash mid-save
// leaves the old file, and reloaded on start. Loading is all or nothing: every
// line is checked first, and an error names file:line and what is wrong.
#pragma once

#include <string>

#include "base/expected.hpp"
#include "telemetry/param_table.hpp"

namespace autochroma::telemetry {

std::string formatParamFile(const ParamTable& table);
base::Status saveParamFile(const ParamTable& table, const std::string& path);

// `source` names the text in errors (the path).
base::Status applyParamText(ParamTable& table, const std::string& text, const std::string& source);
base::Status loadParamFile(ParamTable& table, const std::string& path);

}  // namespace autochroma::telemetry
