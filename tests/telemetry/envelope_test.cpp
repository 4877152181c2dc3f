// Every envelope kind survives the trip robot -> TUNNEL chunks -> station, the
// compressed payloads decode to what was sent, and a field this build does
// not know survives a parse and re-serialise (schema evolution).
#include <google/protobuf/unknown_field_set.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "telemetry/streamer.hpp"
#include "telemetry_test_support.hpp"
#include "vision/wire/model_messages.hpp"
#include "vision/wire/thumbnail.hpp"
#include "wire/image_messages.hpp"
#include "wire/rle_codec.hpp"

namespace autochroma::telemetry {
namespace {

using google::protobuf::util::MessageDifferencer;
using namespace wire;  // NOLINT(google-build-using-namespace): the codecs under test
using vision::colorMapDigest;
using vision::colorModelFromMessage;
using vision::colorModelMessage;
using vision::labelsFromThumbnail;
using vision::segmentedThumbnail;

std::vector<Envelope> sampleBodies() {
  std::vector<Envelope> out(11);
  Status* s = out[0].mutable_status();
  s->set_state_path("Learning > LearningColor > Moving");
  s->set_state_id(5);
  s->set_color_index(1);
  s->set_color_count(3);
  s->set_colors_learnt(1);
  s->set_color("blue");
  s->set_time_in_state_s(1.5);
  s->set_rotation_rad(0.25);
  s->set_cpu_load(0.3f);
  s->set_frame_rate_hz(30.0f);
  Transition* t = out[1].mutable_transition();
  t->set_from_state(4);
  t->set_to_state(5);
  t->set_from_name("SelectTarget");
  t->set_to_name("Moving");
  t->set_event(5);
  t->set_event_name("Tick");
  t->set_time_s(12.25);
  t->set_to_path("Learning > LearningColor > Moving");
  models::ColorModel* m = out[2].mutable_color_model();
  m->set_name("yellow");
  m->set_type(models::HISTOGRAM);
  m->mutable_histogram()->add_bins(64);
  m->mutable_histogram()->add_bins(64);
  m->mutable_histogram()->add_bins(64);
  for (uint32_t i = 0; i < 400; ++i) {  // several TUNNEL chunks
    m->mutable_histogram()->add_bin_index(i * 37);
    m->mutable_histogram()->add_bin_count(i % 9 + 1);
  }
  m->set_samples(2000);
  m->set_p_value(0.01);
  m->set_valid(true);
  ColorMapDigest* d = out[3].mutable_color_map_digest();
  d->set_version(2);
  d->set_crc32(0xDEADBEEF);
  d->set_cell_count(1u << 21);
  d->add_cells_per_color(100);
  d->add_cells_per_color(200);
  d->set_unlabeled_cells((1u << 21) - 300);
  d->add_color_names("yellow");
  d->add_color_names("blue");
  Pose* p = out[4].mutable_pose();
  p->set_x_m(1.25);
  p->set_y_m(-0.5);
  p->set_theta_rad(3.0);
  for (int k = 0; k < 9; ++k)
    p->add_covariance(k % 4 == 0 ? 0.01f : 0.0f);
  p->set_particle_spread_m(0.1f);
  Detection* det = out[5].mutable_detections()->add_detections();
  det->set_kind("beacon");
  det->set_landmark(2);
  det->set_bearing_rad(0.1f);
  det->set_distance_m(1.5f);
  det->set_has_distance(true);
  det->set_confidence(0.9f);
  det->set_box_x1(10);
  det->set_box_y1(20);
  ProbabilityGrid grid{4, 3, 0.05f, -1.0f, -2.0f, {}, {}};
  for (int i = 0; i < 12; ++i)
    grid.free_probability.push_back(static_cast<float>(i) / 11.0f);
  *out[6].mutable_free_space_map() = freeSpaceMapMessage(grid);
  vision::LabelImage labels(160, 120);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      labels.at(x, y) = x < 80 ? 0 : (y < 60 ? 1 : vision::kUnlabeled);
  *out[7].mutable_thumbnail() = segmentedThumbnail(labels, 80);
  EventLog::Entry* e = out[8].mutable_event_log()->add_entries();
  e->set_time_s(3.0);
  e->set_severity(EventLog::WARNING);
  e->set_text("command Pause refused in this state");
  models::FreeSpaceModel* fs = out[9].mutable_free_space_model();
  fs->mutable_free()->set_kind(models::FreeSpaceModel::GMM);
  fs->mutable_free()->set_space(models::FreeSpaceModel::NORMALIZED_RGB);
  fs->mutable_free()->mutable_mixture()->set_dims(2);
  fs->mutable_free()->mutable_mixture()->add_weights(1.0);
  for (double v : {0.3, 0.4})
    fs->mutable_free()->mutable_mixture()->add_means(v);
  for (double v : {1e-3, 0.0, 0.0, 2e-3})
    fs->mutable_free()->mutable_mixture()->add_covariances(v);
  fs->set_theta(0.004);
  fs->set_f_measure(0.89);
  MapHealth* h = out[10].mutable_map_health();
  MapHealth::Color* yellow = h->add_colors();
  yellow->set_name("yellow");
  yellow->set_state(MapHealth::FAILED);
  yellow->set_share(0.42f);
  yellow->set_baseline_share(0.91f);
  yellow->set_divergence(1.5f);
  yellow->set_p_value(0.0f);
  yellow->set_luminance_ratio(0.6f);
  yellow->set_window_pixels(2400);
  yellow->set_bad_windows(3);
  h->set_global_change(false);
  h->set_auto_relearn(true);
  h->set_relearn_count(1);
  return out;
}

void publish(Telemetry& t, const Envelope& e) {
  switch (e.body_case()) {
    case Envelope::kStatus:
      return t.publishStatus(e.status());
    case Envelope::kTransition:
      return t.publishTransition(e.transition());
    case Envelope::kColorModel:
      return t.publishColorModel(0, e.color_model());
    case Envelope::kColorMapDigest:
      return t.publishColorMapDigest(e.color_map_digest());
    case Envelope::kPose:
      return t.publishPose(e.pose());
    case Envelope::kDetections:
      return t.publishDetections(e.detections());
    case Envelope::kFreeSpaceMap:
      return t.publishFreeSpaceMap(e.free_space_map());
    case Envelope::kThumbnail:
      return t.publishThumbnail(e.thumbnail());
    case Envelope::kFreeSpaceModel:
      return t.publishFreeSpaceModel(e.free_space_model());
    case Envelope::kMapHealth:
      return t.publishMapHealth(e.map_health());
    case Envelope::kEventLog:
      return t.publishEvent(e.event_log().entries(0).severity(), e.event_log().entries(0).text());
    case Envelope::BODY_NOT_SET:
      break;
  }
  FAIL() << "no body";
}

TEST(Envelope, EveryKindRoundTripsThroughTunnelChunks) {
  testing::LoopbackPair pair;
  hal::ManualClock clock(5'000'000);
  Telemetry robot(pair.robot(), clock, {});
  const std::vector<Envelope> bodies = sampleBodies();
  for (const Envelope& e : bodies)
    publish(robot, e);
  robot.poll();
  testing::Station station;
  station.drain(pair.station());
  ASSERT_EQ(station.envelopes.size(), bodies.size());
  EXPECT_EQ(station.parser().stats().crc_errors, 0U);
  // They arrive by priority (the transition first), each with its sequence.
  std::vector<bool> seen(bodies.size(), false);
  for (const Envelope& got : station.envelopes) {
    ASSERT_LT(got.sequence(), bodies.size());
    const size_t i = got.sequence();
    EXPECT_FALSE(seen[i]);
    seen[i] = true;
    EXPECT_EQ(got.time_us(), 5'000'000);
    if (got.body_case() == Envelope::kEventLog) {
      // publishEvent stamps the entry with the clock.
      EXPECT_EQ(got.event_log().entries(0).text(), bodies[i].event_log().entries(0).text());
      EXPECT_DOUBLE_EQ(got.event_log().entries(0).time_s(), 5.0);
      continue;
    }
    Envelope expected = bodies[i];
    expected.set_sequence(got.sequence());
    expected.set_time_us(got.time_us());
    EXPECT_TRUE(MessageDifferencer::Equals(got, expected)) << got.DebugString();
  }
}

TEST(Envelope, UnknownFieldsSurviveAReserialisation) {
  Envelope e;
  e.set_sequence(7);
  e.mutable_pose()->set_x_m(1.0);
  std::string bytes = e.SerializeAsString();
  // Field 1000, varint 42: what a newer robot might add.
  bytes += std::string("\xC0\x3E\x2A", 3);
  Envelope old_reader;
  ASSERT_TRUE(old_reader.ParseFromString(bytes));
  const auto& unknown = old_reader.GetReflection()->GetUnknownFields(old_reader);
  ASSERT_EQ(unknown.field_count(), 1);
  EXPECT_EQ(unknown.field(0).number(), 1000);
  EXPECT_EQ(unknown.field(0).varint(), 42U);
  const std::string again = old_reader.SerializeAsString();
  EXPECT_EQ(again.size(), bytes.size());
  Envelope reparsed;
  ASSERT_TRUE(reparsed.ParseFromString(again));
  EXPECT_EQ(reparsed.GetReflection()->GetUnknownFields(reparsed).field(0).varint(), 42U);
  EXPECT_EQ(reparsed.pose().x_m(), 1.0);
}

TEST(Rle8, RoundTripsAndNamesTheBadPair) {
  std::vector<uint8_t> raster(1000, 3);
  raster[10] = 7;
  raster.push_back(9);
  const std::string coded = encodeRle8(raster);
  EXPECT_LT(coded.size(), 20U);
  const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(coded.data()),
                                       coded.size());
  auto back = decodeRle8(bytes, raster.size());
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), raster);
  auto short_raster = decodeRle8(bytes, raster.size() - 5);
  ASSERT_FALSE(short_raster.ok());
  EXPECT_NE(short_raster.error().find("byte offset"), std::string::npos) << short_raster.error();
  EXPECT_FALSE(decodeRle8(bytes.first(3), raster.size()).ok());  // odd length
  EXPECT_FALSE(decodeRle8(bytes.first(2), raster.size()).ok());  // stops short
}

TEST(ImageMessages, ThumbnailKeepsLabelsAndGridKeepsQuantisedProbabilities) {
  vision::LabelImage labels(320, 240);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      labels.at(x, y) = static_cast<vision::Label>((x / 40 + y / 40) % 3);
  const ImageThumbnail t = segmentedThumbnail(labels, 80);
  EXPECT_EQ(t.width(), 80U);
  EXPECT_EQ(t.height(), 60U);
  EXPECT_LT(t.data().size(), 80U * 60U / 2);
  auto back = labelsFromThumbnail(t);
  ASSERT_TRUE(back.ok()) << back.error();
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x)
      ASSERT_EQ(back.value().at(x, y), labels.at(4 * x, 4 * y));

  ProbabilityGrid g{3, 2, 0.1f,
                    0, 0, {0.0f, 0.5f, 1.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f, -1.0f},
                    {}};
  auto decoded = gridFromMessage(freeSpaceMapMessage(g));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  const auto& f = decoded.value().free_probability;
  ASSERT_EQ(f.size(), 6U);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_NEAR(f[1], 0.5f, 1.0f / 254);
  EXPECT_EQ(f[2], 1.0f);
  EXPECT_TRUE(std::isnan(f[3]));
  EXPECT_EQ(f[4], 1.0f);  // clamped
  EXPECT_EQ(f[5], 0.0f);
  EXPECT_TRUE(decoded.value().occupancy_probability.empty());
  FreeSpaceMap bad = freeSpaceMapMessage(g);
  bad.set_width(4);
  auto err = gridFromMessage(bad);
  ASSERT_FALSE(err.ok());
  EXPECT_NE(err.error().find("free_probability"), std::string::npos) << err.error();
}

TEST(ImageMessages, AFusedMapKeepsItsFrameAndTheRobotsPose) {
  ProbabilityGrid g{2, 2, 0.05f, -1.0f, 2.0f, {1.0f, 0.0f, 0.5f, 1.0f}, {0.0f, 1.0f, 0.5f, 0.0f}};
  g.frame = FreeSpaceMap::ODOMETRY;
  g.robot_x_m = 0.25f;
  g.robot_y_m = -3.5f;
  g.robot_theta_rad = 1.5f;
  g.views_fused = 12;
  auto back = gridFromMessage(freeSpaceMapMessage(g));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().frame, FreeSpaceMap::ODOMETRY);
  EXPECT_EQ(back.value().robot_x_m, 0.25f);
  EXPECT_EQ(back.value().robot_y_m, -3.5f);
  EXPECT_EQ(back.value().robot_theta_rad, 1.5f);
  EXPECT_EQ(back.value().views_fused, 12U);
  EXPECT_EQ(back.value().occupancy_probability[1], 1.0f);

  // An old robot's map says nothing of its frame: it was one view.
  FreeSpaceMap old = freeSpaceMapMessage(g);
  old.clear_frame();
  EXPECT_EQ(gridFromMessage(old).value().frame, FreeSpaceMap::VIEW);

  FreeSpaceMap unknown = freeSpaceMapMessage(g);
  unknown.set_frame(static_cast<FreeSpaceMap::Frame>(7));
  auto err = gridFromMessage(unknown);
  ASSERT_FALSE(err.ok());
  EXPECT_NE(err.error().find("FreeSpaceMap.frame"), std::string::npos) << err.error();

  FreeSpaceMap flat = freeSpaceMapMessage(g);
  flat.set_resolution_m(0.0f);
  err = gridFromMessage(flat);
  ASSERT_FALSE(err.ok());
  EXPECT_NE(err.error().find("resolution_m"), std::string::npos) << err.error();
}

TEST(ModelMessages, GaussianAndHistogramRoundTrip) {
  vision::GaussianModel g;
  g.add(vision::Color3{{100, 120, 140}});
  g.add(vision::Color3{{104, 118, 141}});
  auto back = colorModelFromMessage(colorModelMessage(g, {"red", 0.5, 2, true, 1, 3.0}));
  ASSERT_TRUE(back.ok()) << back.error();
  const auto& gb = std::get<vision::GaussianModel>(back.value());
  EXPECT_DOUBLE_EQ(gb.mean()[0], g.mean()[0]);
  EXPECT_DOUBLE_EQ(gb.variance()[1], g.variance()[1]);

  vision::HistogramModel h;
  for (int i = 0; i < 50; ++i)
    h.add(vision::Color3{{static_cast<uint8_t>(i * 5), 30, 200}});
  const models::ColorModel hm = colorModelMessage(h, {"floor", 0.001, 50, true, 2, 9.0});
  EXPECT_EQ(hm.type(), models::HISTOGRAM);
  auto hb = colorModelFromMessage(hm);
  ASSERT_TRUE(hb.ok()) << hb.error();
  const auto& hh = std::get<vision::HistogramModel>(hb.value());
  EXPECT_EQ(hh.total(), h.total());
  EXPECT_EQ(hh.occupiedBins(), h.occupiedBins());
  models::ColorModel broken = hm;
  broken.mutable_histogram()->add_bin_index(1);
  auto err = colorModelFromMessage(broken);
  ASSERT_FALSE(err.ok());
  EXPECT_NE(err.error().find("floor"), std::string::npos);
}

TEST(ModelMessages, DigestCountsCellsPerColour) {
  vision::ColorMap map(vision::Quantizer{}, {"a", "b"});
  auto cells = map.mutableCells();
  cells[0] = 0;
  cells[1] = 1;
  cells[2] = 1;
  const ColorMapDigest d = colorMapDigest(map, 4);
  EXPECT_EQ(d.version(), 4U);
  ASSERT_EQ(d.cells_per_color_size(), 2);
  EXPECT_EQ(d.cells_per_color(0), 1U);
  EXPECT_EQ(d.cells_per_color(1), 2U);
  EXPECT_EQ(d.unlabeled_cells(), cells.size() - 3);
  const ColorMapDigest d2 = colorMapDigest(map, 5);
  EXPECT_EQ(d.crc32(), d2.crc32());
  cells[5] = 0;
  EXPECT_NE(colorMapDigest(map, 6).crc32(), d.crc32());
}

}  // namespace
}  // namespace autochroma::telemetry
