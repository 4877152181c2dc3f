// The free-space model file: what a robot with a laser learnt, saved, and
// loaded by a robot with only a camera. Trained models survive the round trip
// exactly; every kind of damage is refused with the file's name and where in
// it (the byte offset of a bad header field, the message field of a bad
// model), and nothing is loaded.
#include "freespace/model_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "base/crc32.hpp"
#include "base/random.hpp"
#include "freespace/laser_labeler.hpp"
#include "hal/ycbcr.hpp"
#include "support/two_region_views.hpp"

namespace autochroma::freespace {
namespace {

using Model = models::FreeSpaceModel;

using testing::allValid;
using testing::twoRegionView;

std::vector<LabelledView> views(int count, uint64_t seed) {
  std::vector<LabelledView> out;
  for (int i = 0; i < count; ++i)
    out.push_back(twoRegionView(6 + (i * 7) % 20, seed * 100 + static_cast<uint64_t>(i)));
  return out;
}

// Every colour the camera can give, once, in a 4096 x 4096 / 8 grid: one
// pixel per 2x2x2 YCbCr block, so two models that classify it alike agree on
// every lookup-table cell (the table has 7 bits a channel).
cv::Mat everyColour() {
  cv::Mat view(512, 4096, CV_8UC3);
  for (int i = 0; i < 512 * 4096; ++i) {
    uint8_t* px = view.ptr<uint8_t>() + 3 * static_cast<size_t>(i);
    px[0] = static_cast<uint8_t>(2 * ((i >> 14) & 127));
    px[1] = static_cast<uint8_t>(2 * ((i >> 7) & 127));
    px[2] = static_cast<uint8_t>(2 * (i & 127));
  }
  return view;
}

// The documented layout, written here independently of encodeModelFile.
std::vector<uint8_t> fileWithPayload(const std::string& payload, uint32_t version = 1) {
  std::vector<uint8_t> out = {'A', 'C', 'F', 'S', 'P', 'A', 'C', 'E'};
  const auto put = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i)
      out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  };
  const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(payload.data()),
                                       payload.size());
  put(version);
  put(static_cast<uint32_t>(payload.size()));
  put(base::crc32(bytes));
  out.insert(out.end(), bytes.begin(), bytes.end());
  return out;
}

// A small valid model written by hand: a 4-bin RGB histogram with two cells.
Model handHistogram() {
  Model m;
  auto* c = m.mutable_free();
  c->set_kind(Model::HISTOGRAM);
  c->set_space(Model::RGB);
  auto* h = c->mutable_histogram();
  h->set_bins_per_channel(4);
  h->set_total(30);
  h->add_bin_index(0);
  h->add_bin_count(10);
  h->add_bin_index(21);
  h->add_bin_count(20);
  m.set_theta(0.01);
  return m;
}

// A valid one-component GMM in normalised RGB (two feature dimensions).
Model handGmm() {
  Model m;
  auto* c = m.mutable_free();
  c->set_kind(Model::GMM);
  c->set_space(Model::NORMALIZED_RGB);
  auto* mix = c->mutable_mixture();
  mix->set_dims(2);
  mix->add_weights(1.0);
  mix->add_means(0.3);
  mix->add_means(0.33);
  for (double v : {0.001, 0.0, 0.0, 0.001})
    mix->add_covariances(v);
  m.set_theta(0.02);
  return m;
}

class ModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "model_file_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  void write(const std::string& name, const std::vector<uint8_t>& bytes) const {
    std::ofstream out(path(name), std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  // loadModel's error for these bytes written to a file `name`.
  std::string loadError(const std::string& name, const std::vector<uint8_t>& bytes) const {
    write(name, bytes);
    auto loaded = loadModel(path(name));
    EXPECT_FALSE(loaded.ok()) << name;
    return loaded.ok() ? std::string() : loaded.error();
  }

  std::string dir_;
};

struct RoundTripCase {
  const char* name;
  ClassifierKind kind;
  FeatureSpace space;
  int components;
  bool obstacle_model;
};

class ModelFileRoundTrip : public ModelFile, public ::testing::WithParamInterface<RoundTripCase> {};

TEST_P(ModelFileRoundTrip, ATrainedModelLoadsWithTheSameThetaAndClassifiesAlike) {
  const RoundTripCase& p = GetParam();
  TrainerSettings s;
  s.kind = p.kind;
  s.space = p.space;
  s.bins = 10;
  s.components = p.components;
  s.obstacle_model = p.obstacle_model;
  s.max_samples = 3000;
  s.restarts = 1;
  FreeSpaceClassifier trained;
  const base::Status ok = trained.train(views(5, 1), views(2, 2), allValid(), s);
  ASSERT_TRUE(ok.ok()) << ok.error();
  const Model message = trained.toMessage();
  EXPECT_EQ(message.has_obstacle(), p.obstacle_model);

  const base::Status saved = saveModel(message, path("model.bin"));
  ASSERT_TRUE(saved.ok()) << saved.error();
  auto loaded = loadModel(path("model.bin"));
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const FreeSpaceClassifier& back = loaded.value();
  EXPECT_TRUE(back.trained());
  EXPECT_EQ(back.theta(), trained.theta());
  EXPECT_EQ(back.components(), trained.components());
  EXPECT_EQ(back.parameterCount(), trained.parameterCount());
  EXPECT_EQ(back.trainingPixels(), trained.trainingPixels());
  EXPECT_EQ(back.settings().kind, p.kind);
  EXPECT_EQ(back.settings().space, p.space);
  EXPECT_EQ(back.settings().obstacle_model, p.obstacle_model);
  // What is saved again is what was saved.
  EXPECT_EQ(back.toMessage().SerializeAsString(), message.SerializeAsString());

  // The same class for every colour the camera can give, and the same scores.
  const cv::Mat colours = everyColour();
  const cv::Mat valid = cv::Mat::ones(colours.rows, colours.cols, CV_8UC1);
  cv::Mat a, b;
  trained.classify(colours, valid, a);
  back.classify(colours, valid, b);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_GT(cv::countNonZero(a == kFree), 0);  // not trivially all one class
  const std::vector<LabelledView> test = views(3, 3);
  EXPECT_EQ(back.score(test, allValid()).laser, trained.score(test, allValid()).laser);

  // The bytes on disk are encodeModelFile's, in the documented layout.
  std::ifstream in(path("model.bin"), std::ios::binary);
  const std::vector<uint8_t> disk((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  EXPECT_EQ(disk, encodeModelFile(message));
  EXPECT_EQ(disk, fileWithPayload(message.SerializeAsString()));
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, ModelFileRoundTrip,
    ::testing::Values(RoundTripCase{"HistogramNrgb", ClassifierKind::kHistogram,
                                    FeatureSpace::kNormalizedRgb, 1, false},
                      RoundTripCase{"GmmNrgbTwoComponents", ClassifierKind::kGmm,
                                    FeatureSpace::kNormalizedRgb, 2, false},
                      RoundTripCase{"HistogramRgbWithObstacles", ClassifierKind::kHistogram,
                                    FeatureSpace::kRgb, 1, true},
                      RoundTripCase{"GmmHsWithObstacles", ClassifierKind::kGmm,
                                    FeatureSpace::kHueSaturation, 1, true}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST_F(ModelFile, DecodesWhatItEncodes) {
  for (const Model& m : {handHistogram(), handGmm()}) {
    auto decoded = decodeModelFile(encodeModelFile(m), "mem");
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    EXPECT_EQ(decoded.value().SerializeAsString(), m.SerializeAsString());
    auto c = FreeSpaceClassifier::fromMessage(decoded.value());
    ASSERT_TRUE(c.ok()) << c.error();
    EXPECT_EQ(c.value().theta(), m.theta());
  }
}

// Every decode error starts with the source and says where.
void expectDecodeError(const std::vector<uint8_t>& bytes, const std::string& where) {
  auto r = decodeModelFile(bytes, "robot7/model.bin");
  ASSERT_FALSE(r.ok()) << where;
  EXPECT_EQ(r.error().rfind("robot7/model.bin: ", 0), 0U) << r.error();
  EXPECT_NE(r.error().find(where), std::string::npos) << r.error();
}

TEST_F(ModelFile, RefusesAnEmptyOrTruncatedHeader) {
  expectDecodeError({}, "truncated header: 0 bytes");
  const std::vector<uint8_t> good = encodeModelFile(handHistogram());
  for (size_t n : {1UL, 8UL, 12UL, 19UL})
    expectDecodeError({good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n)},
                      "truncated header: " + std::to_string(n) + " bytes");
}

TEST_F(ModelFile, RefusesBadMagicAndVersionAtTheirOffsets) {
  std::vector<uint8_t> bytes = encodeModelFile(handHistogram());
  bytes[3] ^= 0x20;  // "ACFsPACE"
  expectDecodeError(bytes, "bad magic at byte offset 0");
  expectDecodeError(fileWithPayload(handHistogram().SerializeAsString(), 2),
                    "version 2 at byte offset 8");
  expectDecodeError(fileWithPayload(handHistogram().SerializeAsString(), 0),
                    "version 0 at byte offset 8");
}

TEST_F(ModelFile, RefusesALengthThatDisagreesWithTheFile) {
  const std::vector<uint8_t> good = encodeModelFile(handHistogram());
  std::vector<uint8_t> shorter(good.begin(), good.end() - 1);
  expectDecodeError(shorter, "at byte offset 12");
  std::vector<uint8_t> longer = good;
  longer.push_back(0);
  expectDecodeError(longer, "at byte offset 12");
  // A header alone, claiming a payload.
  expectDecodeError({good.begin(), good.begin() + 20}, "at byte offset 12");
  // A length too large to be a model, whatever follows.
  std::vector<uint8_t> huge = good;
  for (size_t k = 12; k < 16; ++k)
    huge[k] = 0xFF;
  expectDecodeError(huge, "at byte offset 12");
}

TEST_F(ModelFile, RefusesAFlippedPayloadOrChecksumByte) {
  const std::vector<uint8_t> good = encodeModelFile(handGmm());
  ASSERT_GT(good.size(), 21U);
  for (size_t at : {20UL, good.size() / 2, good.size() - 1, 16UL, 19UL}) {
    std::vector<uint8_t> bad = good;
    bad[at] ^= 0x01;
    expectDecodeError(bad, "checksum mismatch over bytes 20..");
  }
}

TEST_F(ModelFile, RefusesAPayloadThatIsNotAModelMessage) {
  // A field 1 with wire type 7, which protobuf does not have; and a
  // length-delimited field 1 running past the end. Both with valid CRCs.
  for (const std::string& payload : {std::string("\x0F", 1), std::string("\x0A\x7F\x01", 3)}) {
    expectDecodeError(fileWithPayload(payload),
                      "payload at byte offset 20 is not a FreeSpaceModel");
  }
  // An empty payload is a valid empty message, which then names its first bad field.
  auto empty = decodeModelFile(fileWithPayload(""), "mem");
  ASSERT_TRUE(empty.ok()) << empty.error();
  auto c = FreeSpaceClassifier::fromMessage(empty.value());
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().rfind("free.", 0), 0U) << c.error();
}

// fromMessage's error for `m`, which decodes fine, and loadModel's for it on disk.
struct BadModel {
  const char* name;
  Model model;
  const char* field;  // the error must start with it
};

std::vector<BadModel> badModels() {
  std::vector<BadModel> out;
  {
    Model m = handGmm();
    m.mutable_free()->mutable_mixture()->add_means(0.5);  // 3 means for 1 x 2
    out.push_back({"mixture means of the wrong size", m, "free.mixture: 1 weights need 2 means"});
  }
  {
    Model m = handGmm();
    m.mutable_free()->mutable_mixture()->mutable_covariances()->RemoveLast();
    out.push_back({"mixture covariances of the wrong size", m, "free.mixture: 1 weights"});
  }
  {
    Model m = handGmm();
    m.mutable_free()->mutable_mixture()->set_dims(4);
    out.push_back({"mixture dims beyond 3", m, "free.mixture.dims"});
  }
  {
    Model m = handGmm();
    m.mutable_free()->mutable_mixture()->set_covariances(3, -0.001);
    out.push_back({"covariance not positive definite", m, "free.mixture.covariances[0]"});
  }
  {
    Model m = handGmm();
    m.mutable_free()->mutable_mixture()->set_weights(0, 0.5);
    out.push_back({"weights not summing to 1", m, "free.mixture.weights"});
  }
  {
    Model m = handGmm();
    m.mutable_free()->mutable_mixture()->set_means(0, std::numeric_limits<double>::quiet_NaN());
    out.push_back({"mean not finite", m, "free.mixture.means"});
  }
  {
    Model m = handGmm();
    m.mutable_free()->set_space(Model::RGB);  // 3 dimensions, the mixture has 2
    out.push_back({"mixture dims not the space's", m, "free.mixture"});
  }
  {
    Model m = handHistogram();
    m.mutable_free()->mutable_histogram()->set_bin_index(1, 64);  // 4^3 = 64 bins
    out.push_back({"histogram bin_index out of range", m, "free.histogram.bin_index[1]: 64"});
  }
  {
    Model m = handHistogram();
    m.mutable_free()->mutable_histogram()->add_bin_index(3);
    out.push_back({"histogram index and count sizes differ", m, "free.histogram: 3 bin_index"});
  }
  {
    Model m = handHistogram();
    m.mutable_free()->mutable_histogram()->set_bins_per_channel(0);
    out.push_back({"histogram of no bins", m, "free.histogram.bins_per_channel"});
  }
  {
    Model m = handHistogram();
    m.mutable_free()->mutable_histogram()->set_bins_per_channel(257);
    out.push_back({"histogram of too many bins", m, "free.histogram.bins_per_channel"});
  }
  {
    Model m = handHistogram();
    for (int i = 0; i < 2; ++i)
      m.mutable_free()->mutable_histogram()->set_bin_count(i, 0);
    out.push_back({"histogram all zero", m, "free.histogram"});
  }
  {
    Model m = handHistogram();
    m.mutable_free()->set_kind(static_cast<Model::Kind>(7));
    out.push_back({"unknown kind", m, "free.kind"});
  }
  {
    Model m = handHistogram();
    m.mutable_free()->set_kind(Model::KIND_UNSPECIFIED);
    out.push_back({"unspecified kind", m, "free.kind"});
  }
  {
    Model m = handHistogram();
    m.mutable_free()->set_space(static_cast<Model::Space>(9));
    out.push_back({"unknown space", m, "free.space"});
  }
  {
    Model m = handHistogram();
    m.set_theta(1.5);
    out.push_back({"theta above 1", m, "theta"});
  }
  {
    Model m = handHistogram();
    m.set_theta(-0.01);
    out.push_back({"theta below 0", m, "theta"});
  }
  {
    Model m = handHistogram();
    m.set_theta(std::numeric_limits<double>::quiet_NaN());
    out.push_back({"theta NaN", m, "theta"});
  }
  {
    Model m = handHistogram();
    *m.mutable_obstacle() = handGmm().free();  // a GMM beside a histogram
    out.push_back({"obstacle model of another kind", m, "obstacle"});
  }
  {
    Model m = handHistogram();
    m.mutable_obstacle()->set_kind(Model::HISTOGRAM);
    m.mutable_obstacle()->set_space(Model::RGB);  // no bins
    out.push_back({"obstacle histogram of no bins", m, "obstacle.histogram.bins_per_channel"});
  }
  return out;
}

TEST_F(ModelFile, RefusesModelsThatDecodeButAreNotValidNamingTheField) {
  for (const BadModel& bad : badModels()) {
    SCOPED_TRACE(bad.name);
    auto decoded = decodeModelFile(encodeModelFile(bad.model), "mem");
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    auto c = FreeSpaceClassifier::fromMessage(decoded.value());
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().rfind(bad.field, 0), 0U) << c.error();
    // On disk: the path, then the field.
    const std::string error = loadError("bad.bin", encodeModelFile(bad.model));
    EXPECT_EQ(error.rfind(path("bad.bin") + ": " + bad.field, 0), 0U) << error;
  }
}

TEST_F(ModelFile, LoadNamesTheFileAndTheOffsetOfItsDamage) {
  std::vector<uint8_t> bad = encodeModelFile(handHistogram());
  bad[9] = 7;  // version 0x0701
  const std::string error = loadError("damaged.bin", bad);
  EXPECT_EQ(error.rfind(path("damaged.bin") + ": ", 0), 0U) << error;
  EXPECT_NE(error.find("byte offset 8"), std::string::npos) << error;
  const std::string empty = loadError("empty.bin", {});
  EXPECT_EQ(empty.rfind(path("empty.bin") + ": truncated header", 0), 0U) << empty;
}

TEST_F(ModelFile, AMissingFileNamesItsPath) {
  const std::string missing = path("no-such-model.bin");
  auto loaded = loadModel(missing);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().find(missing), std::string::npos) << loaded.error();
  // Saving where there is no directory names the path too, and writes nothing.
  const std::string nowhere = path("no-such-dir/model.bin");
  const base::Status saved = saveModel(handHistogram(), nowhere);
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().find(nowhere), std::string::npos) << saved.error();
  EXPECT_FALSE(std::filesystem::exists(nowhere));
}

TEST_F(ModelFile, SavingReplacesAnOlderModelWhole) {
  ASSERT_TRUE(saveModel(handGmm(), path("model.bin")).ok());
  ASSERT_TRUE(saveModel(handHistogram(), path("model.bin")).ok());
  auto loaded = loadModel(path("model.bin"));
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  EXPECT_EQ(loaded.value().settings().kind, ClassifierKind::kHistogram);
  EXPECT_EQ(loaded.value().theta(), 0.01);
}

}  // namespace
}  // namespace autochroma::freespace
