// `experiment freespace-drive` in shards (experiment_shard.hpp). The plan is
// every seed x every route x the three robots (camera, laser, blind), in that
// order; a trial is one robot on one route with one seed. A camera trial
// needs its seed's learnt model: the shard that runs it learns that seed
// itself (once a seed per shard), so a record carries whether the model came
// through and its F, from which merge writes the notes' mean F as the
// unsharded run does. Seed 1's panels of freespace-drive-seed1.png are drawn
// from the robots' maps, which a record does not carry: the shard that ran
// the trial writes its panel beside the shard file as a binary PPM
// (freespace-drive.shard-I-of-N.trial-K.ppm), the record names it with its
// size and CRC-32, and merge reads it back only if both match.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/sim/experiment_shard.hpp"
#include "app/sim/sim_freespace_drive.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

// One trial of the plan as a record: the trial's results (without its
// driver and paths, which only the picture needs), whether it ran, and for
// a camera trial its seed's learning.
struct DriveRecord {
  bool ok = false;
  std::string error;
  bool learnt = false;  // camera: the seed's model was learnt and received
  double learnt_f = 0.0;
  DriveTrial trial;     // sensing, seed and route always; the rest when ok
  std::string picture;  // "" or "NAME SIZE crc32 XXXXXXXX" of the panel
};

std::string driveRecord(const DriveRecord& record);
base::Expected<DriveRecord> parseDriveRecord(const std::string& fields);

// What the plan is made of, as shard settings and back.
struct DrivePlan {
  int seeds = 1;
  std::string world;
  std::string world_digest;  // CRC-32 of the world file as loaded
  double max_time_s = 900.0;
  int legs_per_route = 7;
  int routes = 0;
  double route_m = 0.0;  // the routes' total length
  size_t trials() const { return static_cast<size_t>(seeds) * static_cast<size_t>(routes) * 3; }
};
std::vector<std::pair<std::string, std::string>> drivePlanSettings(const DrivePlan& plan);
// Errors name the file and line.
base::Expected<DrivePlan> drivePlanFromSettings(const std::vector<ShardSetting>& settings);

// A panel (CV_8UC3) as a binary PPM (P6), and back; errors give the byte.
std::string panelPpm(const cv::Mat& panel);
base::Expected<cv::Mat> parsePanelPpm(const std::string& bytes);

// `experiment merge` of freespace-drive's shards: the tables, the timings
// and the picture, those of the unsharded run.
int freespaceDriveMerge(const MergedShards& merged, const std::string& out);

}  // namespace autochroma::app
