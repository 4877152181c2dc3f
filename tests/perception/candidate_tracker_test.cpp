// The candidate region frame by frame: found where the world model, the pose
// and visual feedback put it, sampled there, and Valid() where the feedback
// last found it, for the frame it was tracked in, whenever it is asked.
#include "perception/candidate_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "perception/landmark_localiser.hpp"
#include "perception/landmarks.hpp"
#include "vision/color_map.hpp"

namespace autochroma::perception {
namespace {

constexpr vision::Color3 kRoom{{128, 128, 128}};
constexpr vision::Color3 kPost{{200, 60, 160}};

// One post 10 cm wide and 30 cm tall, 1 m ahead of a robot at the origin.
planning::WorldModel onePost() {
  planning::WorldModel world;
  world.colors = {"post"};
  planning::CandidateRegion post{"post", 0, 1.0, 0.0, 0.15, 0.1, 0.3, {}};
  post.depth_m = 0.1;
  world.regions.push_back(post);
  return world;
}

const hal::Pose2D kAt{0.0, 0.0, 0.0};
const hal::CameraPose kLens{0.18, 0.0, 0.0};
const hal::CameraIntrinsics kCamera{};

// The room with the post painted `shift_px` to the right of its prediction:
// the legs slipped.
hal::Frame postFrame(const planning::WorldModel& world, int shift_px) {
  hal::Frame frame(kCamera.width_px, kCamera.height_px);
  const planning::ImageBox b = planning::innerBox(
      planning::expectedView(world.regions[0], kAt, kCamera, kLens), kCamera, shift_px, 0.0);
  for (int y = 0; y < frame.height_px; ++y) {
    for (int x = 0; x < frame.width_px; ++x) {
      const bool post = x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
      const vision::Color3& c = post ? kPost : kRoom;
      std::copy(c.c.begin(), c.c.end(), frame.pixel(x, y));
    }
  }
  return frame;
}

// A frame segmented and tracked: the labels and regions outlive the call, as
// valid() needs.
class Tracked {
 public:
  explicit Tracked(const planning::WorldModel& world)
      : localiser_(buildLandmarkTable(world), kCamera, localization::ParticleFilterParams{}, {}) {}
  void track(CandidateTracker& tracker, const hal::Frame& frame, const vision::ColorMap& map) {
    frame_ = frame;
    localiser_.segment(frame_.view(), map);
    tracker.track({frame_, localiser_.labels(), localiser_.regions(), kAt, kCamera, kLens},
                  {0, 0, known_, true, {}});
  }

 private:
  LandmarkLocaliser localiser_;
  hal::Frame frame_;
  std::array<bool, 1> known_{};
};

vision::ColorMap emptyMap(const planning::WorldModel& world) {
  return vision::ColorMap(vision::Quantizer{}, world.colors);
}

// The map once the post's colour is learnt.
vision::ColorMap postMap(const planning::WorldModel& world) {
  vision::ColorMap map = emptyMap(world);
  map.mutableCells()[map.quantizer().index(kPost)] = 0;
  return map;
}

TEST(CandidateTracker, FindsTheUnlabelledCandidateWhereFeedbackPutsIt) {
  const planning::WorldModel world = onePost();
  CandidateTracker tracker(world, {}, {});
  Tracked seen(world);
  seen.track(tracker, postFrame(world, 25), emptyMap(world));
  ASSERT_TRUE(tracker.found());
  const planning::ImageBox& p = tracker.predictedBox();
  const planning::ImageBox& s = tracker.sampleBox();
  EXPECT_NEAR(0.5 * (s.x0 + s.x1) - 0.5 * (p.x0 + p.x1), 25.0, 3.0) << "slid onto the post";
  EXPECT_LT(s.area(), p.area()) << "shrunk, its edges left out";
  ASSERT_FALSE(tracker.pixels().empty());
  EXPECT_TRUE(std::all_of(tracker.pixels().begin(), tracker.pixels().end(),
                          [](const vision::Color3& c) { return c == kPost; }))
      << "the post's pixels, none of the room";
  EXPECT_FALSE(tracker.valid()) << "its colour is not learnt yet";
}

TEST(CandidateTracker, NothingIsFoundOrValidWithoutATarget) {
  const planning::WorldModel world = onePost();
  CandidateTracker tracker(world, {}, {});
  hal::Frame frame = postFrame(world, 0);
  LandmarkLocaliser localiser(buildLandmarkTable(world), kCamera, {}, {});
  const vision::ColorMap map = postMap(world);
  localiser.segment(frame.view(), map);
  tracker.track({frame, localiser.labels(), localiser.regions(), kAt, kCamera, kLens}, {});
  EXPECT_FALSE(tracker.found());
  EXPECT_FALSE(tracker.valid());
  EXPECT_TRUE(tracker.predictedBox().empty());
  // Facing away, the post is not in view: nothing to validate either.
  tracker.track({frame, localiser.labels(), localiser.regions(), {0.0, 0.0, 3.1}, kCamera, kLens},
                {0, 0, {}, true, {}});
  EXPECT_FALSE(tracker.found());
  EXPECT_FALSE(tracker.valid());
}

TEST(CandidateTracker, ValidLooksWhereFeedbackLastFoundTheObject) {
  const planning::WorldModel world = onePost();
  const hal::Frame slipped = postFrame(world, 25);
  // Learnt where the search found it, the post's colour is valid there.
  CandidateTracker tracker(world, {}, {});
  Tracked seen(world);
  seen.track(tracker, slipped, emptyMap(world));
  ASSERT_TRUE(tracker.found());
  seen.track(tracker, slipped, postMap(world));
  EXPECT_FALSE(tracker.found()) << "nothing unlabelled left";
  // A new target pose forgets the feedback, but this frame was tracked with it.
  tracker.forgetFeedback();
  EXPECT_TRUE(tracker.valid());
  // The control: without that feedback, the post is 25 px from where the pose
  // puts it, beyond the check's reach.
  CandidateTracker fresh(world, {}, {});
  Tracked again(world);
  again.track(fresh, slipped, postMap(world));
  EXPECT_FALSE(fresh.valid());
  // Where the pose puts it, it is valid without feedback.
  again.track(fresh, postFrame(world, 0), postMap(world));
  EXPECT_TRUE(fresh.valid());
}

}  // namespace
}  // namespace autochroma::perception
