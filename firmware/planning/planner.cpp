#include "planning/planner.hpp"

#include <cmath>

namespace autochroma::planning {

double fDistance(double distance_m, const PlannerWeights& w) {
  return w.distance * std::exp(-distance_m / w.distance_scale_m);
}

double fSize(double area_m2, const PlannerWeights& w) {
  return w.size * (1.0 - std::exp(-area_m2 / w.size_scale_m2));
}

double seenArea(const CandidateRegion& region) {
  if (!region.on_floor) return region.area();
  // A floor marking is seen foreshortened, and a long thin one (a field
  // line) shows a few pixels of its width wherever the robot stands: it
  // counts as a square of its narrow side. The carpet stays large.
  const double narrow = std::min(region.width_m, region.height_m);
  return narrow * narrow;
}

double fUnique(const CandidateRegion& region, std::span<const bool> known,
               const PlannerWeights& w) {
  for (ColorIndex need : region.needs) {
    if (need < 0 || static_cast<size_t>(need) >= known.size() ||
        !known[static_cast<size_t>(need)]) {
      return 0.0;
    }
  }
  return w.unique;
}

double Planner::score(int region, const hal::Pose2D& robot, std::span<const bool> known) const {
  const CandidateRegion& r = world_.regions[static_cast<size_t>(region)];
  const hal::Pose2D target =
      bestTargetPose(r, robot, camera_, world_.bounds, view_, world_.regions);
  const double d = std::hypot(target.x_m - robot.x_m, target.y_m - robot.y_m);
  return fDistance(d, weights_) + fSize(seenArea(r), weights_) + fUnique(r, known, weights_);
}

int Planner::bestRegion(ColorIndex color, const hal::Pose2D& robot,
                        std::span<const bool> known) const {
  int best = -1;
  double best_score = 0.0;
  for (size_t i = 0; i < world_.regions.size(); ++i) {
    if (world_.regions[i].color != color) continue;
    const double s = score(static_cast<int>(i), robot, known);
    if (best < 0 || s > best_score) {
      best = static_cast<int>(i);
      best_score = s;
    }
  }
  return best;
}

std::optional<Choice> Planner::bestColorToLearn(const hal::Pose2D& robot,
                                                std::span<const bool> known,
                                                std::span<const bool> pending) const {
  std::optional<Choice> best;
  for (size_t c = 0; c < world_.colors.size() && c < pending.size(); ++c) {
    if (!pending[c]) continue;
    const int region = bestRegion(static_cast<ColorIndex>(c), robot, known);
    if (region < 0) continue;
    const double s = score(region, robot, known);
    if (!best || s > best->score) {
      const bool waits =
          fUnique(world_.regions[static_cast<size_t>(region)], known, weights_) == 0.0;
      best = Choice{static_cast<ColorIndex>(c), region, s, waits};
    }
  }
  return best;
}

}  // namespace autochroma::planning
