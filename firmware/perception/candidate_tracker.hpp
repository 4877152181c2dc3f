// The candidate region in each frame: Algorithm 1's TargetRegionFound (line
// 8), the samples of line 9, and Valid() (line 18).
//
// Where the candidate object should be comes from the world model, the pose
// and the lens: the paper's Regions[Color][i] "dynamically modified by the
// robot, based on its pose and geometric principles". Before its colour is
// learnt it shows as unlabelled pixels there; once learnt, as its label. With
// an empty map the whole frame is one unlabelled region, so the prediction,
// not connectivity, picks the candidate's pixels out. Visual feedback then
// moves the prediction onto the object: a known neighbour stacked with it
// (neighbour_anchor.hpp) and the most uniform placement near it
// (candidate_search.hpp), with what stands before it hidden (occluders.hpp).
// The samples are the unlabelled pixels of the placement found
// (candidate_pixels.hpp).
//
// Valid() (valid_check.hpp) looks where visual feedback last found the object,
// not where the pose alone puts it: a few degrees of heading error move a band
// 0.7 m away by more than its own width, and the model learnt there is right.
// It is evaluated when asked, of the frame track() was last given, with the
// feedback of the frames before it, and at most once a frame: the machine
// asks on its first frame in Validating, while it walks to a candidate of a
// colour it is refining, and when Time[Color] ends a colour between learning
// and validation; not every frame.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "hal/camera.hpp"
#include "hal/frame.hpp"
#include "hal/pose.hpp"
#include "perception/candidate_search.hpp"
#include "perception/neighbour_anchor.hpp"
#include "perception/valid_check.hpp"
#include "planning/navigation.hpp"
#include "planning/target_pose.hpp"
#include "planning/world_model.hpp"
#include "vision/color_space.hpp"
#include "vision/gaussian_model.hpp"
#include "vision/label_image.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception {

struct CandidateTrackerParams {
  int min_region_px = 30;  // a predicted box smaller than this is no candidate
  // TargetRegionFound: this share of the predicted box is still unlabelled.
  double min_unlabeled_fraction = 0.5;
  // A needed neighbour colour must cover this many pixels around the box.
  int min_neighbour_px = 10;
  // TargetRegionFound: the best placement near the prediction must be this
  // uniform (RMS colour deviation, 8-bit units): a box straddling the object
  // and what is behind it is not a candidate.
  double max_region_sigma = 16.0;
  // Samples come from this central share of the found box's width and height.
  double sample_shrink = 0.7;
  // A floor is sampled only where its pixels' floor points lie this far
  // inside it, and as far from other floor paint and standing objects: the
  // pose is this uncertain (planning/floor_geometry.hpp).
  double floor_margin_m = 0.15;
  // And a floor is a candidate only with this many such pixels in view.
  size_t min_floor_px = 150;
  // Valid(): the colour segments its object and not the rest (valid_check.hpp).
  ValidParams valid;
  // TargetRegionFound: at least this share of the object's predicted box is
  // inside the image. A sliver at the border, glimpsed while walking, is too
  // little to learn from and too easily the wrong thing.
  double min_in_view_fraction = 0.8;
  // "Once it gets close to the target location, the robot searches for image
  // regions": candidates count only where the object is at most this factor
  // (plus margin) farther than from the target pose. From farther away it is
  // small, the prediction's error is large beside it, and the search slides
  // onto whatever unlabelled thing is next to it.
  double search_distance_factor = 1.5;
  double search_distance_margin_m = 0.3;
  // A floor's samples include the walls of its colour in view, less the
  // boxes, grown by this factor, of other standing objects before them.
  double wall_sample_exclusion = 1.5;
  // Standing objects nearer than the candidate by this much (beyond their
  // half depths) hide their boxes, grown by occluder_grow, from the search
  // and the samples (occluders.hpp).
  double occluder_margin_m = 0.05;
  double occluder_grow = 1.3;
  CandidateSearchParams search;
  // Refining a known colour from another object (refinement_targets.hpp),
  // only placements whose mean chroma lies within this distance (8-bit units)
  // of the colour's learnt mean, scaled with its luminance, count. The band
  // next to the one refined is as uniform and as unlabelled, and its colour
  // is not known yet: chroma tells them apart.
  double refine_max_chroma_distance = 20.0;
  AnchorParams anchor;  // a known neighbour moves the prediction (neighbour_anchor.hpp)
  planning::RegionCheckParams region_check;
};

// One segmented frame and where it was taken from. The labels and regions
// are read again by valid(): they must stay as they are until the next track().
struct TrackedFrame {
  const hal::Frame& frame;
  const vision::LabelImage& labels;
  const vision::RegionExtractor& regions;
  hal::Pose2D pose;
  hal::CameraIntrinsics camera;
  hal::CameraPose lens;
};

// What is looked for in it.
struct CandidateTarget {
  int region = -1;  // index into the world model's regions; -1: nothing
  planning::ColorIndex color = -1;
  std::span<const bool> known;  // by colour: which neighbours can anchor the prediction
  // The robot stands at the station being sampled (planning/stations.hpp).
  bool at_station = true;
  // Refining the colour, known already: its learnt mean picks the placement,
  // and the neighbours it needs are not asked for (its chroma tells it apart).
  std::optional<vision::Vec3> refine_reference;
};

class CandidateTracker {
 public:
  // `view` is the planner's: what the candidate looks like from its target pose.
  CandidateTracker(const planning::WorldModel& world, const CandidateTrackerParams& params,
                   const planning::ViewParams& view);

  // Finds `target` in `seen`: found(), the boxes and the samples change; the
  // visual feedback is kept for the next frames.
  void track(const TrackedFrame& seen, const CandidateTarget& target);
  // A new target pose: the feedback of the last one no longer applies.
  void forgetFeedback() { feedback_dx_px_ = feedback_dy_px_ = 0.0; }

  // TargetRegionFound in the last frame.
  bool found() const { return found_; }
  // Valid(): the target's colour shows as its object in the last frame, and
  // nowhere it should not. False when the object was not in view.
  bool valid() const;
  // Where the candidate should be in the last frame, and where it was found
  // (and sampled); empty when it was not.
  const planning::ImageBox& predictedBox() const { return predicted_; }
  const planning::ImageBox& sampleBox() const { return box_; }
  // The found candidate's pixels (line 9's samples, before the learner picks).
  std::span<const vision::Color3> pixels() const { return pixels_; }

 private:
  // Where a known neighbour stacked with the candidate shows, relative to its
  // prediction; zero when none shows.
  ImageOffset neighbourShift(const planning::CandidateRegion& candidate, const TrackedFrame& seen,
                             std::span<const bool> known) const;
  // Visual feedback: the placement of the candidate found near its
  // prediction, the boxes and samples set; false when there is none.
  bool search(const planning::CandidateRegion& candidate, const planning::ExpectedView& view,
              const TrackedFrame& seen, const CandidateTarget& target);

  const planning::WorldModel& world_;
  CandidateTrackerParams params_;
  planning::ViewParams view_;
  // What may hide the floor: the ball too, which the walk pushes aside.
  std::vector<planning::Obstacle> occluders_;
  // Every region of the floor and the paint on it, candidates or not (lines).
  std::vector<planning::CandidateRegion> floor_paint_;

  bool found_ = false;
  planning::ImageBox predicted_;
  planning::ImageBox box_;
  std::vector<vision::Color3> pixels_;
  // Where the search last found the object, relative to the prediction
  // (image px): the visual feedback Valid() trusts over the pose.
  double feedback_dx_px_ = 0.0;
  double feedback_dy_px_ = 0.0;
  CandidateSearch search_;
  vision::LabelImage search_labels_;  // the labels less what stands before the candidate

  // What valid() checks, captured by track() with the feedback of the frames
  // before: set when the object was in view.
  struct ValidProbe {
    planning::ColorIndex color = -1;
    bool on_floor = false;
    planning::ExpectedView view;
    double dx_px = 0.0;
    double dy_px = 0.0;
    hal::Pose2D pose;
    hal::CameraIntrinsics camera;
    hal::CameraPose lens;
    const vision::LabelImage* labels = nullptr;
    const vision::RegionExtractor* regions = nullptr;
  };
  std::optional<ValidProbe> probe_;
  mutable std::optional<bool> valid_;  // valid() of this frame, once asked
  mutable std::vector<int> room_top_;  // paintsTheRoom()'s scratch, per column
};

}  // namespace autochroma::perception
