// A free-space learning run in the simulator (seed 001): the wheeled robot
// with its omnidirectional camera and laser drives a maze world's route, and
// the free-space machine collects, labels, trains, validates and publishes.
// What `autochroma freespace` and `experiment freespace` share.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "freespace/labelled_view.hpp"
#include "freespace/trainer.hpp"
#include "hal/frame.hpp"
#include "util/expected.hpp"
#include "world.pb.h"

namespace autochroma::app {

struct FreeSpaceRunOptions {
  freespace::TrainerSettings trainer;
  uint64_t seed = 1;
  double max_time_s = 900.0;  // simulated
  int max_attempts = 2;       // drives of the route before the machine gives up
  // One line per state change, when set.
  std::function<void(const std::string&)> log;
  // Called with the learnt model when the machine publishes it.
  std::function<void(const freespace::FreeSpaceClassifier&)> publish;
};

struct FreeSpaceRun {
  std::string world;
  std::string final_state;  // Done, Failed, Aborted, or the state at the time limit
  bool ok = false;          // reached Done
  std::string error;        // why not, in words
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double travelled_m = 0.0;
  double stalled_s = 0.0;  // simulated time the body was blocked while the wheels turned
  int attempts = 0;
  double bird_eye_metres_per_px = 0.0;
  cv::Mat valid;  // the bird-eye pixels that see the floor through the mirror
  std::vector<freespace::LabelledView> train, held_out, test;
  freespace::FreeSpaceClassifier classifier;
  freespace::Scores test_scores;    // the model on the test views
  freespace::Scores label_quality;  // the laser's labels against ground truth
  hal::Frame last_omni;             // for pictures
  std::vector<std::string> transitions;
};

util::Expected<FreeSpaceRun> runFreeSpace(const world::World& world,
                                          const FreeSpaceRunOptions& options);

}  // namespace autochroma::app
