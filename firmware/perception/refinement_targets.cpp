#include "perception/refinement_targets.hpp"

#include <algorithm>
#include <cmath>

#include "planning/occlusion.hpp"

namespace autochroma::perception {

std::vector<int> refinementCandidates(const planning::WorldModel& world, planning::ColorIndex color,
                                      std::span<const int> tried, const hal::Pose2D& robot) {
  const auto needed_beside = [&](const planning::CandidateRegion& r) {
    return std::any_of(world.regions.begin(), world.regions.end(),
                       [&](const planning::CandidateRegion& n) {
                         return &n != &r && planning::stackedTogether(r, n) &&
                                std::find(n.needs.begin(), n.needs.end(), color) != n.needs.end();
                       });
  };
  std::vector<int> out;
  for (size_t i = 0; i < world.regions.size(); ++i) {
    const planning::CandidateRegion& r = world.regions[i];
    const int index = static_cast<int>(i);
    if (r.color != color || r.on_floor || r.face ||
        std::find(tried.begin(), tried.end(), index) != tried.end() || !needed_beside(r)) {
      continue;
    }
    out.push_back(index);
  }
  const auto distance = [&](int i) {
    const planning::CandidateRegion& r = world.regions[static_cast<size_t>(i)];
    return std::hypot(r.x_m - robot.x_m, r.y_m - robot.y_m);
  };
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) { return distance(a) < distance(b); });
  return out;
}

}  // namespace autochroma::perception
