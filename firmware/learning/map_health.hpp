// The map-health monitor (issue 27; seed 000's "the robot could automatically
// detect the changes in illumination and adapt to them"): whether each learnt
// colour's model still describes what the robot sees of that colour now.
//
// Its evidence is the pixels of the objects the robot expects to see, from its
// pose and the world model (perception/expected_pixels.hpp), per colour, frame
// by frame. Two figures per colour, over a window of frames:
//   - share: the fraction of those pixels the current colour map labels as
//     the expected colour. This is what segmentation accuracy loses when the
//     light changes, so it is what decides.
//   - divergence: KL(window || reference) on a 3-D histogram binned by the
//     reference's quantiles, with a bootstrap p-value from the pooled samples
//     (the two-sample resampling of Algorithm 2, learning/goodness_of_fit.hpp).
//     The reference is what the model was learnt from (or draws from the
//     model, for a colour restored from a state directory). A moved
//     distribution whose pixels still classify right is Suspect, not Failed:
//     a small change costs nothing and triggers nothing.
// Each colour's baseline share is measured over its first windows after it
// is (re)learnt, so the threshold is relative to what that colour scored
// when its model was right, not a constant tuned to one world.
//
// Hysteresis and evidence: a window closes only with enough frames and
// pixels; a colour fails after several bad windows in a row and recovers
// after several good ones; a frame with too few expected pixels (the object
// is occluded, or barely in view) adds nothing; within a window the share is
// a median over frames, so one odd frame or an occluding robot moves nothing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "base/random.hpp"
#include "learning/binned_divergence.hpp"
#include "vision/color_map.hpp"
#include "vision/color_space.hpp"

namespace autochroma::learning {

enum class ColorHealthState : uint8_t {
  kUnknown = 0,  // not learnt, or not enough evidence since it was
  kHealthy = 1,
  kSuspect = 2,  // its pixels have moved, but still classify as it
  kFailed = 3,   // its pixels no longer classify as it: relearn
};

const char* healthStateName(ColorHealthState state);  // "unknown", "healthy", ...

struct MapHealthParams {
  // A window closes with at least this many frames that gave evidence and
  // this many pixels in all.
  int window_frames = 6;
  size_t min_window_pixels = 600;
  // A frame with fewer expected pixels of a colour gives that colour nothing.
  size_t min_frame_pixels = 60;
  // Pixels kept per window for the divergence (a uniform subsample), and of
  // the reference (evenly spaced).
  size_t max_window_samples = 600;
  size_t max_reference_samples = 600;
  // A window's share is this quantile of its frames' shares: an occluder
  // only ever lowers a frame's share, a change of light lowers every frame's.
  double window_share_quantile = 0.75;
  // The first windows after (re)learning measure the colour's baseline
  // share, their median: 3, so that one of them caught in a change of light
  // (a colour seen seldom spans seconds a window) does not set it.
  int baseline_windows = 3;
  // A window is bad when its share is below baseline - max_share_drop.
  double max_share_drop = 0.2;
  int bad_windows_to_fail = 3;
  int good_windows_to_recover = 3;
  // The bootstrap of the divergence: trials, and the p below which the
  // window's distribution has moved from the reference.
  // 100, not 50: with T trials p is at least 1 / (1 + T), and 1/51 can
  // never fall below 0.01. The bootstrap stops early once p < alpha cannot
  // be (Besag & Clifford's sequential p), so a window like its reference
  // costs a few trials, not T.
  int divergence_trials = 100;
  double divergence_alpha = 0.01;
  // This many diverged windows in a row make a colour Suspect; one that
  // does not diverge makes it Healthy again.
  int suspect_windows = 2;
  // The histogram: about this many window pixels a cell (B = 3 at 600).
  double divergence_samples_per_cell = 18.0;
  double divergence_pseudocount = 0.5;
  // A global change: at least this share of the colours that have evidence
  // fail at once (and at least two), or every colour's luminance moved the
  // same way by more than global_luminance_change (ratio of window mean Y
  // to reference mean Y, e.g. 0.25: below 0.75 or above 1.25) while at least
  // one fails.
  double global_fraction = 0.5;
  double global_luminance_change = 0.25;
  // Localisation lost while working, reported (not a change by itself: a
  // slip or a kidnap loses the pose too, and relearning from a lost pose
  // learns little). The colours the robot localises by (beacons' bands,
  // goals) are small, give the pixel evidence above only from near, and are
  // the first a fading light breaks; the filter then loses the pose and the
  // pixel evidence stops with it, which is why coverage (below) needs no
  // pose. Lost: the particle spread above lost_spread_m for lost_after_s in
  // a row, once it has been below since the colours were learnt.
  double lost_spread_m = 0.3;
  double lost_after_s = 3.0;
  // Coverage: the share of the lower half of each frame the map labels with
  // some colour, which needs no pose (the robot's own field fills it). A light
  // that fades takes it down in every frame, before localisation fails; a view
  // of the unlabelled room, or a robot in front, in some. Windows of
  // coverage_window_s take this quantile of their frames; the median of the
  // first coverage_baseline_windows after the map last changed (fed only
  // while the robot patrols, so over several views) is the
  // baseline; coverage_bad_windows in a row more than coverage_drop below it
  // are a global change. Under the lab's steady light windows stay within
  // 0.06 of their baseline; a fade that takes accuracy under 90 % is 0.1-0.2.
  double coverage_window_s = 1.0;
  double coverage_quantile = 0.75;
  int coverage_baseline_windows = 5;
  double coverage_drop = 0.12;
  int coverage_bad_windows = 3;
};

struct ColorHealth {
  ColorHealthState state = ColorHealthState::kUnknown;
  double share = std::numeric_limits<double>::quiet_NaN();  // last window's
  double baseline_share = std::numeric_limits<double>::quiet_NaN();
  double divergence = 0.0;       // last window's KL(window || reference), nats
  double p_value = 1.0;          // its bootstrap p
  double luminance_ratio = 1.0;  // last window's mean Y over the reference's
  size_t window_pixels = 0;      // pixels in the last closed window
  int64_t windows = 0;           // closed since the colour was (re)learnt
  int bad_windows = 0;           // in a row
  int64_t failed_since_us = -1;  // when it entered kFailed; -1 if not failed
};

struct MapHealthReport {
  int64_t time_us = 0;
  std::vector<ColorHealth> colors;  // index = colour
  bool global_change = false;       // colours failing together, or coverage_lost
  bool localisation_lost = false;
  bool coverage_lost = false;
  double coverage = -1.0;           // last window's; -1 none yet
  double coverage_baseline = -1.0;  // -1 not measured yet
};

class MapHealthMonitor {
 public:
  MapHealthMonitor(size_t color_count, MapHealthParams params, uint64_t seed);

  // The colour's model has just been (re)learnt from `reference` (its
  // samples, or draws from its model): the colour starts over in kUnknown,
  // its baseline to be measured.
  void reset(int color, std::span<const vision::Color3> reference);
  // The colour is no longer learnt: no evidence is counted until reset().
  void forget(int color);

  // One frame's evidence for `color`: the pixels where its objects should be
  // and the map the robot labels with now. Ignored for a colour not learnt.
  void observe(int color, std::span<const vision::Color3> pixels, const vision::ColorMap& map,
               int64_t time_us);

  // The localiser's particle spread at a frame (negative: unknown, such as
  // dead reckoning, which says nothing).
  void observeLocalisation(double spread_m, int64_t time_us);
  bool localisationLost() const { return lost_; }
  // The share of the frame's lower half the map labels (0..1).
  void observeCoverage(double labelled_share, int64_t time_us);
  bool coverageLost() const { return coverage_lost_; }

  const ColorHealth& health(int color) const;
  // Colours in kFailed, ascending.
  std::vector<int> failedColors() const;
  bool globalChange() const;
  MapHealthReport report(int64_t time_us) const;
  const MapHealthParams& params() const { return params_; }

 private:
  // One colour: what it was learnt from, and the window being filled.
  struct Track {
    bool learnt = false;
    std::vector<vision::Color3> reference;                        // at most max_reference_samples
    std::array<std::array<uint32_t, 256>, 3> reference_values{};  // per channel
    double reference_mean_y = 0.0;
    std::vector<vision::Color3> window;  // a uniform subsample (reservoir) of its pixels
    size_t window_pixels = 0;
    double window_sum_y = 0.0;
    std::vector<double> frame_shares;     // per frame in the open window
    std::vector<double> baseline_shares;  // of the baseline windows
    int good_windows = 0;                 // in a row, while failed
    int diverged_windows = 0;             // in a row
  };

  void closeWindow(Track& track, ColorHealth& health, int64_t time_us);
  void clearWindow(Track& track);
  // The window's divergence from the reference: health's divergence and p.
  void measureDivergence(const Track& track, ColorHealth& health);

  MapHealthParams params_;
  base::Random rng_;
  std::vector<ColorHealth> health_;
  std::vector<Track> tracks_;
  std::vector<double> shares_scratch_;
  std::vector<uint16_t> cells_scratch_;
  BinnedBootstrap bootstrap_;
  bool lost_armed_ = false;  // the pose was good since the colours were learnt
  int64_t lost_since_us_ = -1;
  bool lost_ = false;
  // Coverage: the open window's frames, the baseline windows, the counters.
  void resetCoverage();
  std::vector<double> coverage_frames_;
  std::vector<double> coverage_baselines_;
  int64_t coverage_window_start_us_ = -1;
  double coverage_ = -1.0;
  double coverage_baseline_ = -1.0;
  int coverage_bad_ = 0;
  bool coverage_lost_ = false;
};

}  // namespace autochroma::learning
