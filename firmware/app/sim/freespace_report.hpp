// report.json and report.md of `autochroma freespace`: the run, the chosen
// parameters, model size, and precision, recall and F (eqs. 9-11) of the
// model on the test views against the laser's labels and ground truth, and of
// the laser's own labels against ground truth.
#pragma once

#include <string>

#include "app/freespace_run.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

std::string freeSpaceReportJson(const FreeSpaceRun& run, const FreeSpaceRunOptions& options,
                                bool camera_only);
std::string freeSpaceReportMarkdown(const FreeSpaceRun& run, const FreeSpaceRunOptions& options,
                                    bool camera_only);
base::Status writeFreeSpaceReport(const FreeSpaceRun& run, const FreeSpaceRunOptions& options,
                                  bool camera_only, const std::string& dir);

}  // namespace autochroma::app
