#include "world/configs.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include "base/atomic_file.hpp"
#include "world/check.hpp"
#include "world/geometry.hpp"
#include "world/parse.hpp"
#include "world/world_checks.hpp"

namespace autochroma::planning {
namespace {

using detail::at;
using detail::Check;
using detail::kDegToRad;

// Moves object `i` and, if it is a whole, its parts with it.
void place(world::World& w, int i, const world::Placement& p) {
  world::Object& o = *w.mutable_objects(i);
  const world::Vec3 from = o.position();
  const world::Vec3 to = p.has_position() ? p.position() : from;
  const double turn_rad = (p.yaw_deg() - o.yaw_deg()) * kDegToRad;
  const double c = std::cos(turn_rad);
  const double s = std::sin(turn_rad);
  const std::string label = o.label();
  for (world::Object& part : *w.mutable_objects()) {
    if (part.part_of() != label || part.label() == label) continue;
    const double dx = part.position().x_m() - from.x_m();
    const double dy = part.position().y_m() - from.y_m();
    world::Vec3& q = *part.mutable_position();
    q.set_x_m(to.x_m() + c * dx - s * dy);
    q.set_y_m(to.y_m() + s * dx + c * dy);
    q.set_z_m(part.position().z_m() + (to.z_m() - from.z_m()));
    part.set_yaw_deg(part.yaw_deg() + (p.yaw_deg() - o.yaw_deg()));
  }
  *o.mutable_position() = to;
  o.set_yaw_deg(p.yaw_deg());
}

// loadConfig() of text already read from `path`.
base::Expected<world::World> configFromText(std::string_view text, const std::string& path) {
  const auto config = parseConfig(text, path);
  if (!config) return base::Error{config.error()};
  const std::filesystem::path base =
      (std::filesystem::path(path).parent_path() / config.value().base()).lexically_normal();
  auto world = loadWorld(base.string());
  if (!world) {
    return base::Error{path + ": base \"" + config.value().base() + "\": " + world.error()};
  }
  return applyConfig(std::move(world).value(), config.value(), path);
}

}  // namespace

base::Expected<world::Config> parseConfig(std::string_view text, const std::string& source) {
  world::Config c;
  if (std::string error = detail::parseText(text, source, &c); !error.empty()) {
    return base::Error{std::move(error)};
  }
  if (!detail::validName(c.name())) {
    return base::Error{source + ": name \"" + c.name() + "\": not a name of [a-z0-9_-]"};
  }
  if (c.base().empty()) return base::Error{source + ": base: the world file is missing"};
  for (int i = 0; i < c.placements_size(); ++i) {
    if (c.placements(i).object().empty()) {
      return base::Error{source + ": " + at("placements", i) + ": object is missing"};
    }
  }
  return c;
}

base::Expected<world::World> applyConfig(world::World base, const world::Config& config,
                                         const std::string& source) {
  std::map<std::string, int> index;
  for (int i = 0; i < base.objects_size(); ++i)
    index.emplace(base.objects(i).label(), i);
  std::map<std::string, int> placed;
  for (int i = 0; i < config.placements_size(); ++i) {
    const world::Placement& p = config.placements(i);
    const std::string field = source + ": " + at("placements", i);
    const auto object = index.find(p.object());
    if (object == index.end()) {
      return base::Error{field + ": object \"" + p.object() + "\" is not in the base world"};
    }
    if (const auto [it, fresh] = placed.emplace(p.object(), i); !fresh) {
      return base::Error{field + ": object \"" + p.object() + "\" is placed already by " +
                         at("placements", it->second)};
    }
    Check check;
    check.vec(field + ".position", p.position());
    check.finite(field + ".yaw_deg", p.yaw_deg());
    if (check.failed()) return base::Error{check.message()};
    place(base, object->second, p);
  }
  if (config.has_start()) *base.mutable_start() = config.start();
  base.set_name(config.name());
  if (const std::string problem = detail::firstProblem(base); !problem.empty()) {
    return base::Error{source + ": with its placements, " + problem};
  }
  return base;
}

base::Expected<world::World> loadConfig(const std::string& path) {
  const auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  return configFromText(text.value(), path);
}

base::Expected<world::World> loadWorldOrConfig(const std::string& path) {
  const auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  // A config names its base at the top level; a world has no such field.
  std::string_view rest = text.value();
  while (!rest.empty()) {
    const size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    if (line.starts_with("base:") || line.starts_with("base :")) {
      return configFromText(text.value(), path);
    }
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return parseWorld(text.value(), path);
}

}  // namespace autochroma::planning
