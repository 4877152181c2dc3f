// The small world the end-to-end tests run Algorithm 1 in: a green mat, a
// yellow box and a blue box under two lamps. Short enough for CI, and judged
// against the renderer's ground truth. One copy, for every suite that needs it.
#pragma once

namespace autochroma::testing {

inline constexpr const char* kSmallWorld = R"(
name: "small"
colors: "yellow" colors: "blue" colors: "green"
field { x_min_m: -2 x_max_m: 2 y_min_m: -1.5 y_max_m: 1.5 }
start { x_m: 0 y_m: 0 theta_deg: 0 }
objects { label: "box_yellow" color: "yellow" geometry: BOX width_m: 0.8 depth_m: 0.3 height_m: 0.3
          position { x_m: 1.8 y_m: 0 z_m: 0.15 } }
objects { label: "box_blue" color: "blue" geometry: BOX width_m: 0.8 depth_m: 0.3 height_m: 0.3
          position { x_m: -1.8 y_m: 0 z_m: 0.15 } }
objects { label: "mat" color: "green" geometry: PLANE width_m: 4.0 height_m: 3.0
          position { x_m: 0 y_m: 0 z_m: 0 } }
localization_colors: "yellow" localization_colors: "blue" localization_colors: "green"
sim {
  ambient: 0.5 noise_sigma: 3 slippage: 0.05 odometry_noise: 0.05 head_jitter_deg: 1
  lights { position { x_m: -1 y_m: 0 z_m: 2.5 } intensity: 0.5 casts_shadows: true }
  lights { position { x_m: 1 y_m: 0 z_m: 2.5 } intensity: 0.5 casts_shadows: true }
  floor { albedo { r: 90 g: 90 b: 90 } }
  room { albedo { r: 170 g: 160 b: 140 } }
  appearance { object: "box_yellow" albedo { r: 235 g: 205 b: 40 } }
  appearance { object: "box_blue" albedo { r: 45 g: 110 b: 220 } }
  appearance { object: "mat" albedo { r: 45 g: 135 b: 60 } }
}
)";

// Three test views for evaluating a map learnt there.
inline constexpr const char* kSmallWorldTestViews = R"(
test_views { x_m: 0.5 y_m: 0 theta_deg: 0 }
test_views { x_m: -0.5 y_m: 0 theta_deg: 180 }
test_views { x_m: 0 y_m: 0.5 theta_deg: 20 }
)";

}  // namespace autochroma::testing
