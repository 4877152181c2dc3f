#include "perception/landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "vision/color_map.hpp"

namespace autochroma::perception {
namespace {

using planning::CandidateRegion;
using planning::WorldModel;

std::string colorName(const WorldModel& world, planning::ColorIndex c) {
  return world.colors[static_cast<std::size_t>(c)];
}

bool usableRegion(const WorldModel& world, const CandidateRegion& r) {
  // A detection's colour is an image label, so the index must be one.
  const bool color_ok = r.color >= 0 && r.color < static_cast<int>(world.colors.size()) &&
                        r.color < vision::kMaxColors;
  return color_ok && std::isfinite(r.x_m) && std::isfinite(r.y_m) && std::isfinite(r.z_m) &&
         r.width_m > 0 && r.height_m > 0 && std::isfinite(r.width_m) && std::isfinite(r.height_m);
}

// Groups regions standing at the same x, y: one object each.
std::vector<std::vector<const CandidateRegion*>> groupByPlace(
    const std::vector<const CandidateRegion*>& regions, double tolerance_m) {
  std::vector<std::vector<const CandidateRegion*>> groups;
  for (const CandidateRegion* r : regions) {
    auto same = std::find_if(groups.begin(), groups.end(), [&](const auto& g) {
      return std::hypot(g.front()->x_m - r->x_m, g.front()->y_m - r->y_m) <= tolerance_m;
    });
    if (same == groups.end()) {
      groups.push_back({r});
    } else {
      same->push_back(r);
    }
  }
  return groups;
}

// Why two stacked regions do not make a beacon, or "".
std::string beaconProblem(const CandidateRegion& top, const CandidateRegion& bottom,
                          const LandmarkTableParams& params) {
  if (top.color == bottom.color) return "two stacked bands of one colour";
  const double gap = (top.z_m - top.height_m / 2) - (bottom.z_m + bottom.height_m / 2);
  if (std::abs(gap) > params.band_adjacency_m) return "stacked bands that do not touch";
  const double ratio =
      std::min(top.width_m, bottom.width_m) / std::max(top.width_m, bottom.width_m);
  if (ratio < params.min_band_width_ratio) return "stacked bands of different widths";
  return "";
}

bool atFieldEnd(const WorldModel& world, const CandidateRegion& r,
                const LandmarkTableParams& params) {
  return r.x_m <= world.bounds.x_min_m + params.goal_end_distance_m ||
         r.x_m >= world.bounds.x_max_m - params.goal_end_distance_m;
}

bool ballShaped(const CandidateRegion& r, const LandmarkTableParams& params) {
  const double size = std::max(r.width_m, r.height_m);
  return size <= params.ball_max_size_m &&
         std::abs(r.width_m - r.height_m) <= params.ball_aspect_tolerance * size &&
         std::abs(r.z_m - r.height_m / 2) <= params.ball_floor_tolerance * r.height_m;
}

// Drops every beacon whose colour order, or goal whose colour, is not unique.
void dropAmbiguous(LandmarkTable& table, const WorldModel& world) {
  std::vector<BeaconSpec> beacons;
  for (const BeaconSpec& b : table.beacons) {
    const auto n = std::count_if(table.beacons.begin(), table.beacons.end(), [&](const auto& o) {
      return o.top_color == b.top_color && o.bottom_color == b.bottom_color;
    });
    if (n == 1) {
      beacons.push_back(b);
    } else {
      table.ignored.push_back("beacon_" + colorName(world, b.top_color) + "_" +
                              colorName(world, b.bottom_color) +
                              ": another beacon has the same colours in the same order");
    }
  }
  std::vector<GoalSpec> goals;
  for (const GoalSpec& g : table.goals) {
    const auto n = std::count_if(table.goals.begin(), table.goals.end(),
                                 [&](const auto& o) { return o.color == g.color; });
    if (n == 1) {
      goals.push_back(g);
    } else {
      table.ignored.push_back("goal_" + colorName(world, g.color) +
                              ": another goal has the same colour");
    }
  }
  table.beacons = std::move(beacons);
  table.goals = std::move(goals);
}

}  // namespace

LandmarkTable buildLandmarkTable(const WorldModel& world, const LandmarkTableParams& params) {
  LandmarkTable table;
  std::vector<const CandidateRegion*> standing;
  for (const CandidateRegion& r : world.regions) {
    if (!usableRegion(world, r)) {
      table.ignored.push_back(r.object + ": unknown colour or a size that is not positive");
    } else if (r.z_m <= params.floor_z_m) {
      table.ignored.push_back(r.object + ": lies on the floor");
      if (std::find(table.floor_colors.begin(), table.floor_colors.end(), r.color) ==
          table.floor_colors.end()) {
        table.floor_colors.push_back(r.color);
      }
    } else {
      standing.push_back(&r);
    }
  }

  // Positions are kept with the specs until the ambiguous ones are dropped.
  std::vector<std::pair<double, double>> beacon_xy;
  std::vector<std::pair<double, double>> goal_xy;
  for (const auto& group : groupByPlace(standing, params.same_place_m)) {
    if (group.size() >= 2) {
      // The top two are the bands; anything under them is a base.
      auto stack = group;
      std::sort(stack.begin(), stack.end(),
                [](const auto* a, const auto* b) { return a->z_m > b->z_m; });
      const CandidateRegion& top = *stack[0];
      const CandidateRegion& bottom = *stack[1];
      if (const std::string problem = beaconProblem(top, bottom, params); !problem.empty()) {
        table.ignored.push_back(top.object + " and " + bottom.object + ": " + problem);
        continue;
      }
      for (std::size_t i = 2; i < stack.size(); ++i)
        table.ignored.push_back(stack[i]->object + ": the base under a beacon");
      BeaconSpec b;
      b.top_color = top.color;
      b.bottom_color = bottom.color;
      b.top_center_z_m = top.z_m;
      b.bottom_center_z_m = bottom.z_m;
      b.top_height_m = top.height_m;
      b.bottom_height_m = bottom.height_m;
      b.width_m = 0.5 * (top.width_m + bottom.width_m);
      if (stack.size() >= 3) b.base_color = stack[2]->color;
      table.beacons.push_back(b);
      beacon_xy.emplace_back(0.5 * (top.x_m + bottom.x_m), 0.5 * (top.y_m + bottom.y_m));
      continue;
    }
    const CandidateRegion& r = *group.front();
    if (atFieldEnd(world, r, params) && r.width_m > r.height_m) {
      table.goals.push_back(GoalSpec{-1, r.color, r.z_m, r.width_m, r.height_m});
      goal_xy.emplace_back(r.x_m, r.y_m);
    } else if (ballShaped(r, params)) {
      table.balls.push_back(BallSpec{r.color, r.z_m, 0.5 * (r.width_m + r.height_m)});
    } else {
      table.ignored.push_back(r.object + ": neither a beacon, a goal nor a ball");
    }
  }

  // Give each spec its position back through its index before filtering.
  for (std::size_t i = 0; i < table.beacons.size(); ++i)
    table.beacons[i].landmark = static_cast<int>(i);
  for (std::size_t i = 0; i < table.goals.size(); ++i)
    table.goals[i].landmark = static_cast<int>(i);
  dropAmbiguous(table, world);

  for (BeaconSpec& b : table.beacons) {
    const auto& [x, y] = beacon_xy[static_cast<std::size_t>(b.landmark)];
    b.landmark = static_cast<int>(table.landmarks.size());
    table.landmarks.push_back(localization::Landmark{
        "beacon_" + colorName(world, b.top_color) + "_" + colorName(world, b.bottom_color), x, y});
  }
  for (GoalSpec& g : table.goals) {
    const auto& [x, y] = goal_xy[static_cast<std::size_t>(g.landmark)];
    g.landmark = static_cast<int>(table.landmarks.size());
    table.landmarks.push_back(localization::Landmark{"goal_" + colorName(world, g.color), x, y});
  }
  return table;
}

}  // namespace autochroma::perception
