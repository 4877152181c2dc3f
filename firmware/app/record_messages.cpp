#include "app/record_messages.hpp"

#include <cstdio>

#include "app/robot_params.hpp"
#include "link/sha256.hpp"
#include "vision/color_map_file.hpp"

#ifndef AUTOCHROMA_VERSION
#error "AUTOCHROMA_VERSION must be the project's version"
#endif

namespace autochroma::app {

const char* firmwareVersion() {
  return AUTOCHROMA_VERSION;
}

record::RecordParams paramsRecord(const color_learning::ColorLearningParams& params,
                                  const planning::PlannerWeights& weights) {
  RobotTunables tunables;
  tunables.learning = params;
  tunables.weights = weights;
  record::RecordParams out;
  // The bindings' getters, not the table's values: no range check and no
  // rounding stands between the field and the record.
  for (const telemetry::NamedBinding& b : robotParamBindings(tunables)) {
    record::RecordParams::Value* v = out.add_values();
    v->set_name(b.name);
    v->set_value(b.binding.get());
  }
  out.set_view_camera_height_m(params.view.camera_height_m);
  return out;
}

base::Status applyParamsRecord(const record::RecordParams& recorded,
                               color_learning::ColorLearningParams& params,
                               planning::PlannerWeights& weights) {
  RobotTunables tunables;
  tunables.learning = params;
  tunables.weights = weights;
  const std::vector<telemetry::NamedBinding> bindings = robotParamBindings(tunables);
  for (const record::RecordParams::Value& v : recorded.values()) {
    const telemetry::NamedBinding* found = nullptr;
    for (const telemetry::NamedBinding& b : bindings)
      if (b.name == v.name()) found = &b;
    if (found == nullptr)
      return base::Error{"recorded parameter " + v.name() + " is not one this firmware has"};
    found->binding.set(v.value());
  }
  // Back whole, not through applyTunables: the recorded values are what
  // the run's fields held, every bound one included.
  params = tunables.learning;
  weights = tunables.weights;
  if (recorded.has_view_camera_height_m())
    params.view.camera_height_m = recorded.view_camera_height_m();
  return base::Ok{};
}

std::string colorMapSha256(const vision::ColorMap& map) {
  const std::vector<uint8_t> bytes = vision::serializeColorMap(map);
  const link::Sha256Digest digest = link::Sha256().digest({bytes});
  std::string hex;
  for (const uint8_t b : digest) {
    char two[3];
    std::snprintf(two, sizeof two, "%02x", b);
    hex += two;
  }
  return hex;
}

}  // namespace autochroma::app
