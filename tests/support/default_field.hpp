// The paper's default configuration of the RoboCup legged field as a world
// model: two goals, four two-colour beacons, the ball, the carpet, lines and
// robots. worlds/lab.textproto carries these regions as data, with more (side
// and goal lines, beacon bases, a second shadow); tests/planning/worlds_test.cpp
// checks that the two agree.
#pragma once

#include "planning/world_model.hpp"

namespace autochroma::testing {

enum FieldColor : int { kPink, kYellow, kBlue, kOrange, kRed, kDarkBlue, kWhite, kGreen, kBlack };

inline planning::WorldModel defaultField() {
  using planning::CandidateRegion;
  planning::WorldModel w;
  w.colors = {"pink", "yellow", "blue", "orange", "red", "dark_blue", "white", "green", "black"};
  w.bounds = {-3.0, 3.0, -2.0, 2.0};
  w.regions = {
      {"goal_yellow", kYellow, -3.0, 0.0, 0.15, 0.8, 0.3, {}},
      {"goal_blue", kBlue, 3.0, 0.0, 0.15, 0.8, 0.3, {}},
      // Beacons: a 10 cm band of each colour; pink is found next to the other.
      {"beacon_py_pink", kPink, -1.35, 1.95, 0.35, 0.1, 0.1, {kYellow}},
      {"beacon_py_yellow", kYellow, -1.35, 1.95, 0.25, 0.1, 0.1, {kPink}},
      {"beacon_yp_pink", kPink, -1.35, -1.95, 0.25, 0.1, 0.1, {kYellow}},
      {"beacon_yp_yellow", kYellow, -1.35, -1.95, 0.35, 0.1, 0.1, {kPink}},
      {"beacon_pb_pink", kPink, 1.35, 1.95, 0.35, 0.1, 0.1, {kBlue}},
      {"beacon_pb_blue", kBlue, 1.35, 1.95, 0.25, 0.1, 0.1, {kPink}},
      {"beacon_bp_pink", kPink, 1.35, -1.95, 0.25, 0.1, 0.1, {kBlue}},
      {"beacon_bp_blue", kBlue, 1.35, -1.95, 0.35, 0.1, 0.1, {kPink}},
      {"ball", kOrange, 0.5, 0.3, 0.04, 0.08, 0.08, {}},
      {"robot_red", kRed, -0.8, -0.6, 0.15, 0.3, 0.15, {kGreen}},
      {"robot_dark_blue", kDarkBlue, 0.9, -0.7, 0.15, 0.3, 0.15, {kGreen}},
      {"centre_line", kWhite, 0.0, 0.0, 0.0, 3.6, 0.05, {kGreen}, true},
      {"carpet", kGreen, 0.0, 0.0, 0.0, 6.0, 4.0, {}, true},
      {"robot_shadow", kBlack, -0.8, -0.6, 0.0, 0.3, 0.3, {kGreen, kRed}, true},
  };
  return w;
}

}  // namespace autochroma::testing
