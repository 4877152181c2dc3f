// Feeds arbitrary bytes to the free-space model file decoder and, when they
// decode, the model to FreeSpaceClassifier::fromMessage. The sanitizers catch
// any bad access; on top of that, every rejection must be a one-line message
// (the decoder's naming the source), a model that loads must give every colour
// a P(free) in [0, 1] and one of the three classes, and it must save to a file
// that loads again with the same threshold.
//
// Work is capped before fromMessage, which compiles 2^21-cell lookup tables:
// histograms above 64^3 bins and mixtures above 16 components are skipped, so
// a 40-byte input cannot ask for a 64 MiB histogram or an hour of densities.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "base/crc32.hpp"
#include "freespace/model_file.hpp"
#include "freespace/trainer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

using autochroma::models::FreeSpaceModel;

constexpr uint64_t kMaxHistogramCells = 64 * 64 * 64;
constexpr int kMaxComponents = 16;
constexpr size_t kHeaderBytes = 20;

void requireOneLine(const std::string& message, const std::string& prefix) {
  if (message.empty() || message.rfind(prefix, 0) != 0 || message.find('\n') != std::string::npos) {
    std::fprintf(stderr, "malformed error message: '%s'\n", message.c_str());
    std::abort();
  }
}

// 125 colours spread over the YCbCr cube, as one row of a view.
const cv::Mat& probeView() {
  static const cv::Mat view = [] {
    cv::Mat v(1, 125, CV_8UC3);
    for (int i = 0; i < 125; ++i) {
      uint8_t* px = v.ptr<uint8_t>(0) + 3 * i;
      px[0] = static_cast<uint8_t>(i / 25 * 63);
      px[1] = static_cast<uint8_t>(i / 5 % 5 * 63);
      px[2] = static_cast<uint8_t>(i % 5 * 63);
    }
    return v;
  }();
  return view;
}

bool affordable(const FreeSpaceModel::Classifier& c) {
  // More than 256 bins is refused before anything is allocated.
  const uint64_t bins = c.histogram().bins_per_channel();
  if (bins <= 256 && bins * bins * bins > kMaxHistogramCells) return false;
  return c.mixture().weights_size() <= kMaxComponents &&
         c.mixture().means_size() <= 3 * kMaxComponents &&
         c.mixture().covariances_size() <= 9 * kMaxComponents;
}

void check(std::span<const uint8_t> input) {
  const std::string source = "<fuzz>";
  auto decoded = autochroma::freespace::decodeModelFile(input, source);
  if (!decoded) {
    requireOneLine(decoded.error(), source + ": ");
    return;
  }
  const FreeSpaceModel& model = decoded.value();
  if (!affordable(model.free()) || !affordable(model.obstacle())) return;
  auto classifier = autochroma::freespace::FreeSpaceClassifier::fromMessage(model);
  if (!classifier) {
    requireOneLine(classifier.error(), "");
    return;
  }
  // Whatever loads answers for every colour: P(free) a number in [0, 1], and
  // a class of the three (probed at a few colours across the YCbCr cube).
  const cv::Mat& probe = probeView();
  cv::Mat p;
  classifier.value().probability(probe, p);
  cv::Mat classes;
  classifier.value().classify(probe, cv::Mat::ones(probe.size(), CV_8UC1), classes);
  for (int i = 0; i < probe.cols; ++i) {
    const float v = p.at<float>(0, i);
    const uint8_t c = classes.at<uint8_t>(0, i);
    if (!(v >= 0.0F && v <= 1.0F) || (c != 0 && c != 1 && c != 255)) {
      std::fprintf(stderr, "colour %d: P(free) %g, class %d\n", i, static_cast<double>(v), c);
      std::abort();
    }
  }
  // What loads, saves: the classifier's message decodes and loads again.
  const FreeSpaceModel again = classifier.value().toMessage();
  auto reloaded =
      autochroma::freespace::decodeModelFile(autochroma::freespace::encodeModelFile(again), source);
  if (!reloaded) {
    std::fprintf(stderr, "re-encoded model does not decode: %s\n", reloaded.error().c_str());
    std::abort();
  }
  auto second = autochroma::freespace::FreeSpaceClassifier::fromMessage(reloaded.value());
  if (!second || second.value().theta() != classifier.value().theta()) {
    std::fprintf(stderr, "a loaded model does not load again: %s\n",
                 second ? "theta differs" : second.error().c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  check(input);
  // A random mutation almost never keeps the length and CRC fields right, so
  // on its own the fuzzer would stop at the header. Decoding a copy with both
  // recomputed explores the message checks behind them.
  if (size >= kHeaderBytes) {
    std::vector<uint8_t> fixed(input.begin(), input.end());
    const auto payload = input.subspan(kHeaderBytes);
    const auto length = static_cast<uint32_t>(payload.size());
    const uint32_t crc = autochroma::base::crc32(payload);
    for (size_t k = 0; k < 4; ++k) {
      fixed[12 + k] = static_cast<uint8_t>(length >> (8 * k));
      fixed[16 + k] = static_cast<uint8_t>(crc >> (8 * k));
    }
    if (fixed != std::vector<uint8_t>(input.begin(), input.end())) check(fixed);
  }
  return 0;
}
