// The light in force at one moment, relative to the world's own: what a
// renderer is relit with (Renderer::setLighting, OmniRenderer::setLighting)
// and what a world's lighting schedule evaluates to (lighting_schedule.hpp).
//
// Factors, not levels, because the floor's and the walls' irradiance is
// linear in each lamp's intensity: E(x) = a * ambient + sum_i f_i * E_i(x).
// The renderer keeps E_i per lamp and re-weights them when the factors
// change, instead of recomputing the light (and its shadows) of the room.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace autochroma::sim {

struct LightingState {
  // One factor per lamp of the scene, in sim.lights' order. A lamp past the
  // end keeps its own intensity (factor 1), so a default state is the world
  // as written.
  std::vector<float> lamps;
  float ambient = 1.0F;  // on sim.ambient
  // On sim.illuminant_gain, r, g, b: the light's colour (both cameras).
  std::array<float, 3> illuminant{1.0F, 1.0F, 1.0F};

  float lamp(size_t i) const { return i < lamps.size() ? lamps[i] : 1.0F; }
  // Every factor 1 (an empty `lamps` counts as all 1).
  bool unchanged() const {
    for (float f : lamps) {
      if (f != 1.0F) return false;
    }
    return ambient == 1.0F && illuminant == std::array<float, 3>{1.0F, 1.0F, 1.0F};
  }
  bool operator==(const LightingState&) const = default;
};

}  // namespace autochroma::sim
