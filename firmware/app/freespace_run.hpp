// A free-space learning run (seed 001) on a robot's HAL: the wheeled robot
// with its omnidirectional camera and laser drives where its operator says,
// and the free-space machine collects, labels, trains, validates and
// publishes. The loop knows the robot only as a hal::RobotHal; the simulated
// robot in a maze world, its scripted operator and its ground truth are
// sim_freespace_run.hpp's. What `autochroma freespace` and
// `experiment freespace` share.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "free_space/free_space_robot.hpp"
#include "freespace/labelled_view.hpp"
#include "freespace/trainer.hpp"
#include "hal/clock.hpp"
#include "hal/frame.hpp"
#include "hal/robot.hpp"
#include "hsm/machine.hpp"
#include "world.pb.h"

namespace autochroma::app {

struct FreeSpaceRun;

// What watches a run from outside: telemetry. Called on the run's thread.
class FreeSpaceRunHook {
 public:
  virtual ~FreeSpaceRunHook() = default;
  // Before the run is built: may change the trainer's settings (telemetry's
  // FS_* parameters). The run trains with what this leaves.
  virtual void configure(freespace::TrainerSettings& /*settings*/) {}
  // Before the machine starts; `clock` is the run's simulated clock.
  virtual void onStart(const hal::Clock& clock) = 0;
  // Receives every transition (nullptr: none).
  virtual hsm::Observer* observer() = 0;
  // After every control cycle, with the machine's active path and leaf.
  virtual void onStep(const std::string& state_path, uint32_t state_id) = 0;
  // When the machine publishes the model it learnt.
  virtual void onPublish(const freespace::FreeSpaceClassifier& classifier,
                         const std::vector<freespace::LabelledView>& test_views,
                         const cv::Mat& valid, double metres_per_px) = 0;
  virtual void onEnd(const FreeSpaceRun& run) = 0;
  // When the laser goes into fault, with why (once per fault).
  virtual void onLaserFault(const std::string& /*reason*/) {}
};

struct FreeSpaceRunOptions {
  freespace::TrainerSettings trainer;
  uint64_t seed = 1;
  double max_time_s = 900.0;  // simulated
  int max_attempts = 2;       // drives of the route before the machine gives up
  // One line per state change, when set.
  std::function<void(const std::string&)> log;
  FreeSpaceRunHook* hook = nullptr;  // not owned
  // A camera-only robot's model: used as it is, nothing is trained.
  std::optional<models::FreeSpaceModel> model;
  // The true class of each pixel of the last omni frame, where a simulator
  // knows it: the labels are then scored against it (label_quality).
  free_space::TruthSource truth;
  // Where the robot really is, where a simulator knows it: only for the
  // report's pose errors (pose_error).
  free_space::TruePoseSource true_pose;
  // Off: the pose is dead reckoning alone, as before scan matching.
  bool scan_matching = true;
  // With `truth`: also label every view from dead reckoning alone and score
  // those labels (label_quality_dead_reckoning), at twice the labelling cost.
  bool compare_dead_reckoning = false;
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
  freespace::Scores test_scores;                     // the model on the test views
  freespace::Scores label_quality;                   // the laser's labels against ground truth
  freespace::Scores label_quality_dead_reckoning;    // with compare_dead_reckoning
  free_space::PoseErrors pose_error;                 // with true_pose: the estimate's
  free_space::PoseErrors pose_error_dead_reckoning;  // and odometry alone's
  freespace::ScanMatchCounts scan_matches;
  hal::Frame last_omni;  // for pictures
  std::vector<std::string> transitions;
};

// Runs on `robot` (which needs an omni camera and a range sensor) until Done,
// Failed, Aborted or max_time_s on its clock; `laser_mount` is where the laser
// sits on the robot. The caller fills `world`, `stalled_s` and `last_omni`,
// which only it knows.
base::Expected<FreeSpaceRun> runFreeSpace(hal::RobotHal& robot, free_space::Operator& op,
                                          const hal::Pose2D& laser_mount,
                                          const FreeSpaceRunOptions& options);

}  // namespace autochroma::app
