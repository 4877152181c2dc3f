// A learning run's row (experiment_tables.hpp) as a shard file record: the
// run's identity (world, model, camera variant, seed) and every result the
// tables and the runs CSVs are made of. The job's world path and functions
// are not kept: the plan (experiment_row_plan.hpp) gives them back.
#pragma once

#include <string>

#include "app/sim/experiment_tables.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

std::string rowRecord(const ExperimentRow& row);
// Errors name the field.
base::Expected<ExperimentRow> parseRowRecord(const std::string& fields);

}  // namespace autochroma::app
