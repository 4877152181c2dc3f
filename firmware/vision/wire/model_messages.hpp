// The learnt colours as telemetry: a vision::ColorModel as models.ColorModel
// (the message models.textproto holds), and a colour map as a digest: enough
// for the ground station to tell whether the map it rebuilt from the streamed
// models is the robot's, without sending 2^21 cells over a radio.
//
// Both ends use it: the firmware to stream, the ground station to rebuild the
// map. It lives beside vision because it needs vision's types, which the
// wire vocabulary in proto/ may not depend on.
#pragma once

#include <cstdint>
#include <string>

#include "base/expected.hpp"
#include "models.pb.h"
#include "telemetry.pb.h"
#include "vision/color_map.hpp"
#include "vision/color_model.hpp"

namespace autochroma::vision {

struct ColorModelFacts {
  std::string name;
  double p_value = -1.0;
  uint64_t samples = 0;
  bool valid = false;
  int attempts = 0;
  double learnt_at_s = -1.0;
};

models::ColorModel colorModelMessage(const ColorModel& model, const ColorModelFacts& facts);
// The inverse, for receivers: fails naming the field that does not fit.
base::Expected<ColorModel> colorModelFromMessage(const models::ColorModel& message);

telemetry::ColorMapDigest colorMapDigest(const ColorMap& map, uint32_t version);

}  // namespace autochroma::vision
