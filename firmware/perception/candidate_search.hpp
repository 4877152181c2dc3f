// TargetRegionFound's visual feedback: where the candidate object really is,
// near where the world model and the pose estimate predict it.
//
// Legs slip, so after a walk and a turn the predicted box can be off by half
// its width; sampling it blindly mixes the object with the wall behind it. The
// objects of a colour-coded world are uniformly painted, so the search slides
// a box of the predicted size over a window around the prediction and keeps
// the placement whose pixels vary least in colour (summed channel variance)
// relative to how much they differ from a ring around the box, among
// placements that are still mostly unlabelled, with a mild penalty for
// straying from the prediction. Integral images make each placement O(1).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hal/frame.hpp"
#include "planning/target_pose.hpp"
#include "vision/label_image.hpp"

namespace autochroma::perception {

struct CandidateSearchParams {
  // The window reaches this many box widths either side: a beacon's band 0.7 m
  // away is 27 px wide, and 8 cm of position error with 4 degrees of heading
  // error put it 32 px off the prediction.
  double search_x = 1.5;
  double search_y = 0.5;  // and this many box heights
  // But never further than this share of the image width (14 degrees of the
  // ERS-7's 57): the error comes from the pose, whose heading and position
  // shift a wide object (a border wall 118 px across) by as many pixels as a
  // narrow one. Searching 1.5 widths of a wall swept the whole image and
  // settled on the unlearnt goal beside it.
  double max_shift_fraction = 0.25;
  int steps = 12;  // placements per box size along each axis, each side
  double drift_penalty = 0.5;
  double min_unlabeled_fraction = 0.5;
  // Score = (variance + noise_var) / (contrast^2 + noise_var): uniform inside,
  // different from the ring around. A box with no ring (it fills the image)
  // counts as contrasting by open_contrast.
  double noise_var = 25.0;
  double open_contrast = 30.0;
  // A placement whose mean colour differs from its ring's by less than this
  // (Euclidean, 8-bit units) is a patch of something uniform, such as the
  // wall beside a mispredicted object, not the object: it is no candidate.
  double min_contrast = 18.0;
  // And every side of the ring must differ from the box by this share of
  // min_contrast^2: a box of wall under a mispredicted object differs from
  // the floor below it, but not from the wall above. Objects of the world
  // are bounded on all four sides: by the wall, the floor or a neighbour.
  double side_share = 0.25;
  // A wall may run on into its same-colour neighbour (the border's next
  // segment), so only above and below must it stand out.
  bool open_ends = false;
  double fills_view_fraction = 0.4;  // boxes this large need no contrast
  // Refining a known colour from another object: only placements whose mean
  // chroma lies within reference_distance of the reference's, scaled by
  // the ratio of their luminances (a dimmer light scales Y, Cb - 128 and
  // Cr - 128 alike), are candidates.
  bool use_reference = false;
  std::array<double, 3> reference{};  // Y, Cb, Cr
  double reference_distance = 20.0;
  // Where the image cuts a placement's ring, the ring cannot show that the
  // box runs past the object: a goal's box slid over the room wall beyond
  // the goal's end at the image's side (5 % of robots_block_yellow_goal's
  // yellow samples were that wall). On those sides the box's own edge
  // strips (a pixel deep) whose mean colour is not its core's under other
  // light (the reference's test, within trim_distance) are peeled off, at
  // most down to half the box. Shading across a cylinder or under a lamp
  // scales luminance and chroma alike, and stays.
  double trim_distance = 20.0;
};

struct CandidateMatch {
  planning::ImageBox box;
  double sigma = 0.0;  // RMS colour deviation in the box, 8-bit units
  bool found = false;
};

class CandidateSearch {
 public:
  // Builds the integral images of one frame and its labels.
  void prepare(const hal::FrameView& frame, const vision::LabelImage& labels);
  CandidateMatch refine(const planning::ImageBox& predicted,
                        const CandidateSearchParams& params) const;
  // The predicted box as it is, found if at least this share is unlabelled:
  // for what does not move when the legs slip (the floor).
  CandidateMatch inPlace(const planning::ImageBox& predicted, double min_unlabeled_fraction) const;

 private:
  struct Sums {
    double n = 0, unlabeled = 0, s[3] = {0, 0, 0}, sq = 0;
  };
  Sums sums(const planning::ImageBox& b) const;
  // Squared colour distances (8-bit units) between a box and the ring around
  // it, whole and its weakest side (left, right, above, below). Where the
  // image cuts the ring away it counts as contrasting by open_contrast.
  struct Contrast {
    double ring2 = 0, weakest_side2 = 0;
  };
  // The ring is a quarter of the box wide on each side (before the image cuts it).
  struct RingDepth {
    int x = 0, y = 0;
  };
  static RingDepth ringDepth(const planning::ImageBox& b) {
    return {(b.x1 - b.x0) / 4 + 1, (b.y1 - b.y0) / 4 + 1};
  }
  Contrast ringContrast(const planning::ImageBox& b, const Sums& inside, double open_contrast,
                        bool open_ends) const;
  // Summed over the three channels.
  static double variance(const Sums& s);
  // Whether the mean colour of `s` is the reference's under other light.
  static bool nearReference(const Sums& s, const CandidateSearchParams& params);
  // Squared chroma distance of `s`'s mean from `ref`'s, `ref` scaled to the
  // luminance of `s` (a dimmer light scales Y, Cb - 128 and Cr - 128 alike).
  static double lightScaledDistance2(const Sums& s, const std::array<double, 3>& ref);
  // The box less its edge strips, on the sides where the image cuts its ring,
  // that are not of its core's colour.
  planning::ImageBox trimCutEdges(const planning::ImageBox& b, double trim_distance) const;

  int w_ = 0, h_ = 0;
  // (w + 1) x (h + 1) each: channel sums, sum of squares, unlabelled count.
  std::vector<double> sum_[3];
  std::vector<double> sq_;
  std::vector<double> unl_;
};

}  // namespace autochroma::perception
