// What a robot's run of Algorithm 1 is tuned by: the paper's thresholds
// (Time[Color], Ang_th), the walk, localisation, the candidate tracker, the
// planner's view and the learner. The application sets some (the lens height,
// the policy), the operator others (telemetry/robot_params.hpp).
#pragma once

#include <cstddef>

#include "learning/color_learner.hpp"
#include "learning/map_health.hpp"
#include "localization/particle_filter.hpp"
#include "perception/candidate_tracker.hpp"
#include "perception/expected_pixels.hpp"
#include "perception/recovery_procedure.hpp"
#include "perception/relocalisation.hpp"
#include "planning/navigation.hpp"
#include "planning/stations.hpp"
#include "planning/target_pose.hpp"
#include "vision/color_map.hpp"

namespace autochroma::color_learning {

inline planning::WalkParams learningWalk() {
  planning::WalkParams w;
  w.heading_tolerance_rad = 0.08;
  return w;
}

// After learning (issue 27): the robot works, watching its map's health.
struct OperatingParams {
  // Off, the run ends at Done as Algorithm 1 does (the experiments' runs);
  // on, it patrols the world's test points after learning until stopped.
  bool enabled = false;
  // AUTO_RELEARN: a detected change relearns what it broke by itself; off,
  // the monitor only reports and the operator decides.
  bool auto_relearn = true;
  learning::MapHealthParams health;
  perception::ExpectedPixelParams evidence;
  // The evidence is gathered every this many frames: the world model's
  // geometry costs more than the rest of a 208x160 frame's work
  // (bench/map_health_bench.cpp), and the monitor's windows do not depend
  // on the rate (a window then spans about 0.8 s at 25 fps).
  int evidence_every_frames = 3;
  // Colours not learnt are tried again this long after the robot began to
  // work, then after twice as long each time (automatic relearning only).
  double retry_after_s = 60.0;
};

struct ColorLearningParams {
  double time_per_color_s = 20.0;                 // Time[Color], "approximately 20 sec"
  double rotation_limit_rad = 6.283185307179586;  // Ang_th = 360 degrees
  int frames_per_pose = 5;          // "repeatedly extracts information from several images"
  size_t min_samples = 100;         // below this, Algorithm 2 has nothing to test
  double search_speed_radps = 0.5;  // rotating in place while searching
  // RequiredMotion(). The robot "stops with the region at the center of its
  // visual field": an object filling 0.6 of the view leaves it at 11 degrees
  // of heading error, the walk's default tolerance.
  planning::WalkParams walk = learningWalk();
  // Localisation during learning; off, the pose is dead reckoning alone.
  bool localize = true;
  localization::ParticleFilterParams filter = localization::leggedFilterParams();
  localization::PoseSigma start_sigma{0.05, 0.05, 0.05};  // the known start pose
  int min_landmark_region_px = 12;
  // TargetRegionFound, the samples and Valid() (perception/candidate_tracker.hpp).
  perception::CandidateTrackerParams candidate;
  // Collecting gives up and plans again after this many frames in a row
  // without the candidate.
  int max_frames_without_candidate = 10;
  // A long wall is sampled at stations along it (planning/stations.hpp).
  planning::StationParams stations;
  // A walk that has lost its pose turns to a known landmark (perception/relocalisation.hpp).
  perception::RelocaliseParams relocalise;
  // Lost near the target with no landmark known, the pose from the world
  // model's geometry (perception/recovery_procedure.hpp).
  perception::RecoveryProcedureParams recovery;
  // Refining a histogram from at most this many other objects
  // (perception/refinement_targets.hpp).
  int max_refinements = 2;
  vision::ColorMapParams map;
  learning::ColorLearnerParams learner;
  planning::ViewParams view;
  OperatingParams operating;
};

}  // namespace autochroma::color_learning
