#include "groundstation/vehicle_state.hpp"

namespace autochroma::groundstation {

std::vector<std::string> colorNames(const VehicleState& state) {
  std::vector<std::string> names;
  if (state.digest)
    names.assign(state.digest->color_names().begin(), state.digest->color_names().end());
  for (const ColorRow& row : state.colors) {
    if (row.index < 0) continue;
    const auto i = static_cast<size_t>(row.index);
    if (names.size() <= i) names.resize(i + 1);
    names[i] = row.model.name();
  }
  return names;
}

}  // namespace autochroma::groundstation
