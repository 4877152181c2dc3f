// Surface textures, shared by the pinhole renderer and the omnidirectional
// one. A texture maps a surface point's two coordinates to an albedo: the
// floor uses (x, y), vertical surfaces (x + y, z), so a wall along x or y
// shows its texture unstretched.
//
// Hashed textures (CARPET, PALETTE) pick each cell's shade or colour by one
// fixed hash of the cell's indices: the same cell always looks the same, and
// two surfaces with the same palette and scale show the same "image" (seed
// 001's Map 2: walls textured like the floor but for their brightness).
#pragma once

#include <array>
#include <cstdint>

#include "sim/scene.hpp"

namespace autochroma::sim {

// A well-mixed 32-bit hash of a cell's indices.
uint32_t hashCell(int32_t i, int32_t j);

// The cell of texture `m` holding the surface coordinate (a, b).
std::array<int32_t, 2> textureCell(const Material& m, float a, float b);

// Albedo at surface coordinates (a, b): the texture, times m.brightness.
std::array<float, 3> albedoAt(const Material& m, float a, float b);

}  // namespace autochroma::sim
