#include "em_benchmarks.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <optional>

#include "base/random.hpp"
#include "em_comparison.hpp"
#include "freespace/classifier/em_fit.hpp"
#include "freespace/classifier/em_mstep.hpp"
#include "freespace/classifier/em_pass.hpp"
#include "freespace/classifier/gaussian_mixture.hpp"
#include "freespace/classifier/kmeans_init.hpp"

namespace autochroma::bench {
namespace {

using freespace::SampleMatrix;

constexpr Eigen::Index kSamples = 100000;
const std::vector<int> kComponents = {1, 3, 6, 8};
// Fixed-iteration fits: one start, exactly this many E-steps (and as many
// M-steps, counting the one from the k-means labels). Their difference over
// the E-steps between them is the cost of one iteration.
constexpr int kShortFit = 2;
constexpr int kLongFit = 12;

std::unique_ptr<em::SklearnBaseline>& sklearn() {
  static std::unique_ptr<em::SklearnBaseline> baseline;
  return baseline;
}

// A floor as the laser labels it: tiles in two shades, the grout between
// them, a shadow and a specular highlight, overlapping, with correlated
// channels (brightness varies more than hue). Features in [0, 1].
SampleMatrix floorSamples() {
  struct Component {
    double weight;
    double r, g, b;
    double sigma;
    double rho;  // channel correlation
  };
  const Component mixture[] = {
      {0.35, 0.55, 0.45, 0.35, 0.045, 0.85}, {0.25, 0.62, 0.50, 0.38, 0.040, 0.80},
      {0.12, 0.40, 0.38, 0.36, 0.030, 0.60}, {0.18, 0.30, 0.25, 0.20, 0.035, 0.90},
      {0.10, 0.82, 0.78, 0.70, 0.030, 0.50},
  };
  base::Random rng(2024);
  SampleMatrix x(3, kSamples);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    double u = rng.uniform();
    size_t k = 0;
    while (k + 1 < std::size(mixture) && u >= mixture[k].weight) {
      u -= mixture[k].weight;
      ++k;
    }
    const Component& c = mixture[k];
    // A shared brightness term gives the correlation rho between channels.
    const double shared = rng.normal();
    const double a = std::sqrt(c.rho);
    const double b = std::sqrt(1.0 - c.rho);
    const double mean[3] = {c.r, c.g, c.b};
    for (Eigen::Index d = 0; d < 3; ++d)
      x(d, i) = mean[d] + c.sigma * (a * shared + b * rng.normal());
  }
  return x;
}

cv::Mat samplesForOpenCv() {
  const SampleMatrix& x = emSamples();
  cv::Mat m(static_cast<int>(x.cols()), 3, CV_64F);
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < 3; ++j)
      m.at<double>(i, j) = x(j, i);
  }
  return m;
}

std::string key(const char* what, int64_t k) {
  return std::string(what) + "/" + std::to_string(k);
}

std::string key(const char* what, int64_t k, int64_t e) {
  return key(what, k) + "/" + std::to_string(e);
}

// The first fits in a process are up to 10x slower: their megabytes of
// buffers are fresh pages, a fault each, until malloc's mmap threshold adapts
// and it keeps them. Fixed iteration counts rule out benchmark's own warm-up.
void warmUp() {
  static const bool warmed = [] {
    bool ok = true;
    for (int i = 0; i < 3; ++i)
      ok = ok && freespace::fitGaussianMixture(emSamples(), freespace::EmOptions{}).ok();
    return ok;
  }();
  benchmark::DoNotOptimize(warmed);
}

// Times the fits of `state` in CPU seconds per fit, records them under `name`
// and sets the counters: the likelihood, the E-steps, and how many times
// slower `baseline`'s median is (when it ran first).
void fitOurs(benchmark::State& state, const freespace::EmOptions& options, const std::string& name,
             const std::string& baseline) {
  warmUp();
  double ll = 0.0;
  int e_steps = 0;
  const double start = em::cpuSeconds();
  for (auto _ : state) {
    auto fit = freespace::fitGaussianMixture(emSamples(), options);
    if (!fit) {
      state.SkipWithError(fit.error().c_str());
      return;
    }
    ll = fit.value().mean_log_likelihood;
    e_steps = fit.value().total_iterations;
    // Not DoNotOptimize(ll): with GCC its read-write "+m" form on a double
    // can clobber the value (google/benchmark issue 903, GCC PR 92597).
    benchmark::DoNotOptimize(fit.value().mixture.means().data());
  }
  const double per_fit = (em::cpuSeconds() - start) / static_cast<double>(state.iterations());
  em::recordFit(name, per_fit, ll, e_steps);
  state.counters["mean_ll"] = ll;
  state.counters["em_iters"] = e_steps;
  if (const auto theirs = em::medianFitSeconds(baseline)) {
    state.counters["x_opencv"] = *theirs / per_fit;
  }
}

// cv::ml::EM with full covariances and its default start (k-means++, 10
// attempts); `e_steps` 0 keeps its default termination (100 iterations or a
// relative gain of FLT_EPSILON).
void fitOpenCv(benchmark::State& state, int k, int e_steps, const std::string& name) {
  const cv::Mat x = samplesForOpenCv();
  cv::Mat log_likelihoods;
  const double start = em::cpuSeconds();
  for (auto _ : state) {
    cv::theRNG().state = 0x12345678;  // its k-means draws from the global RNG
    auto em = cv::ml::EM::create();
    em->setClustersNumber(k);
    em->setCovarianceMatrixType(cv::ml::EM::COV_MAT_GENERIC);
    // Its loop stops early only on a falling likelihood, which does not
    // happen within a few iterations here.
    if (e_steps > 0) em->setTermCriteria(cv::TermCriteria(cv::TermCriteria::COUNT, e_steps, 0.0));
    if (!em->trainEM(x, log_likelihoods, cv::noArray(), cv::noArray())) {
      state.SkipWithError("cv::ml::EM::trainEM failed");
      return;
    }
    benchmark::DoNotOptimize(log_likelihoods.data);
  }
  const double per_fit = (em::cpuSeconds() - start) / static_cast<double>(state.iterations());
  const double ll = cv::mean(log_likelihoods)[0];
  em::recordFit(name, per_fit, ll, e_steps);
  state.counters["mean_ll"] = ll;
}

// The covariance floor (em_fit.hpp) regularises: it lowers the likelihood by
// an amount quadratic in the floor, about 5e-6 nats a sample here at the
// default 1e-6. OpenCV has none (it only clamps eigenvalues at FLT_EPSILON),
// so the like-for-like likelihood is that of the same fit with a floor of
// 1e-9; the timed fit uses the defaults.
constexpr double kLikeForLikeFloor = 1e-9;

void BM_OpenCvEm(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  fitOpenCv(state, k, 0, key("opencv-default", k));
}
BENCHMARK(BM_OpenCvEm)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_EmFit(benchmark::State& state) {
  freespace::EmOptions options;  // the defaults
  options.components = static_cast<int>(state.range(0));
  fitOurs(state, options, key("ours-default", state.range(0)),
          key("opencv-default", state.range(0)));
  const std::string unfloored = key("ours-unfloored", state.range(0));
  if (!em::findFit(unfloored)) {  // untimed, once per K
    freespace::EmOptions o = options;
    o.covariance_floor = kLikeForLikeFloor;
    auto fit = freespace::fitGaussianMixture(emSamples(), o);
    if (fit) em::recordFit(unfloored, 0.0, fit.value().mean_log_likelihood, 0);
  }
  if (const em::FitRecord* r = em::findFit(unfloored)) {
    state.counters["mean_ll_floor1e-9"] = r->mean_ll;
  }
}
BENCHMARK(BM_EmFit)->Arg(1)->Arg(3)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(2);

// scikit-learn's published defaults on our EM: one start, at most 100
// iterations (101 E-steps: sklearn ends with one more), a tolerance of 1e-3
// per sample, plain EM.
void BM_EmSklearnSettings(benchmark::State& state) {
  freespace::EmOptions options;
  options.components = static_cast<int>(state.range(0));
  options.restarts = 1;
  options.max_iterations = 101;
  options.tolerance = 1e-3;
  options.accelerate = false;
  fitOurs(state, options, key("ours-sklearn-settings", state.range(0)), "");
}
BENCHMARK(BM_EmSklearnSettings)->Arg(1)->Arg(3)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_OpenCvEmFixed(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const int e = static_cast<int>(state.range(1));
  fitOpenCv(state, k, e, key("opencv-fixed", k, e));
}
BENCHMARK(BM_OpenCvEmFixed)
    ->ArgsProduct({{1, 3, 6, 8}, {kShortFit, kLongFit}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_EmFixed(benchmark::State& state) {
  freespace::EmOptions options;
  options.components = static_cast<int>(state.range(0));
  options.restarts = 1;
  options.max_iterations = static_cast<int>(state.range(1));
  options.stop_when_converged = false;
  fitOurs(state, options, key("ours-fixed", state.range(0), state.range(1)),
          key("opencv-fixed", state.range(0), state.range(1)));
}
BENCHMARK(BM_EmFixed)
    ->ArgsProduct({{1, 3, 6, 8}, {kShortFit, kLongFit}})
    ->Unit(benchmark::kMillisecond);

// The pieces of one fit, per call: a restart's k-means (k-means++ seeding
// and its first assignment, then Lloyd's iterations), and each EM iteration's
// E-step (fused with the sums, em_pass.hpp) and M-step (em_mstep.hpp, and the
// Cholesky factors of GaussianMixture::fromParameters).
struct Step {
  freespace::SampleMoments all = freespace::sampleMoments(emSamples());
  freespace::EmPass pass{emSamples(), all.mean};
  Eigen::MatrixXd sums;
  std::optional<freespace::GaussianMixture> model;

  explicit Step(int k) {
    freespace::EmOptions o;
    o.components = k;
    o.restarts = 1;
    o.max_iterations = kLongFit;
    model = freespace::fitGaussianMixture(emSamples(), o).value().mixture;
    pass.eStep(*model, sums);
  }
};

void BM_EmEStep(benchmark::State& state) {
  warmUp();
  Step step(static_cast<int>(state.range(0)));
  double ll = 0.0;
  for (auto _ : state) {
    ll = step.pass.eStep(*step.model, step.sums);
    benchmark::DoNotOptimize(step.sums.data());
  }
  state.counters["mean_ll"] = ll / static_cast<double>(kSamples);
}
BENCHMARK(BM_EmEStep)->Arg(1)->Arg(3)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_EmMStep(benchmark::State& state) {
  Step step(static_cast<int>(state.range(0)));
  const freespace::EmOptions defaults;
  for (auto _ : state) {
    freespace::MixtureParameters p =
        freespace::mStep(step.sums, kSamples, defaults.covariance_floor, step.all);
    auto m = freespace::GaussianMixture::fromParameters(std::move(p.weights), std::move(p.means),
                                                        std::move(p.covariances));
    if (!m) state.SkipWithError(m.error().c_str());
    benchmark::DoNotOptimize(m.value().means().data());
  }
}
BENCHMARK(BM_EmMStep)->Arg(1)->Arg(3)->Arg(6)->Arg(8)->Unit(benchmark::kMicrosecond);

// range(1): Lloyd iterations after the seeding (0: the seeding and one
// assignment only, as kmeansPlusPlus counts them).
void BM_KMeans(benchmark::State& state) {
  warmUp();
  const int k = static_cast<int>(state.range(0));
  int iterations = 0;
  for (auto _ : state) {
    base::Random rng(1);
    const freespace::KMeansResult r =
        freespace::kmeansPlusPlus(emSamples(), k, static_cast<int>(state.range(1)), rng);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["assignments"] = iterations;
}
BENCHMARK(BM_KMeans)->ArgsProduct({{3, 6, 8}, {0, 10}})->Unit(benchmark::kMillisecond);

void printLikelihoods(std::ostream& out) {
  out << "\nGMM fit on " << kSamples << " 3-D samples: mean log-likelihood per sample\n"
      << "(target: ours at least 5x faster than OpenCV, and its likelihood equal or better;\n"
      << " like for like, OpenCV having no covariance floor, means ours with floor 1e-9)\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-4s %14s %14s %14s %14s\n", "K", "ours (1e-6)",
                "ours (1e-9)", "opencv", "1e-9 - opencv");
  out << line;
  for (int k : kComponents) {
    const em::FitRecord* ours = em::findFit(key("ours-default", k));
    const em::FitRecord* like = em::findFit(key("ours-unfloored", k));
    const em::FitRecord* theirs = em::findFit(key("opencv-default", k));
    if (!ours || !like || !theirs) continue;
    const double diff = like->mean_ll - theirs->mean_ll;
    // 1e-7 nats: below OpenCV's own stopping tolerance (FLT_EPSILON relative).
    std::snprintf(line, sizeof line, "  K=%-2d %14.7f %14.7f %14.7f %+14.2e  %s\n", k,
                  ours->mean_ll, like->mean_ll, theirs->mean_ll, diff,
                  diff >= -1e-7 ? "equal or better" : "WORSE");
    out << line;
  }
}

}  // namespace

const SampleMatrix& emSamples() {
  static const SampleMatrix x = floorSamples();
  return x;
}

std::vector<Comparison> emComparisons() {
  std::vector<Comparison> c;
  for (int k : {1, 3, 6}) {
    c.push_back({"BM_EmFit/" + std::to_string(k) + "/iterations:2",
                 "BM_OpenCvEm/" + std::to_string(k) + "/iterations:1", 0});
  }
  c.push_back({"BM_EmFit/8/iterations:2", "", 0});
  for (int k : kComponents) {
    c.push_back(
        {"BM_EmEStep/" + std::to_string(k), "", 0, static_cast<double>(kSamples), "sample"});
  }
  for (int k : kComponents)
    c.push_back({"BM_EmMStep/" + std::to_string(k), "", 0});
  for (int k : {3, 6, 8}) {
    for (int lloyd : {0, 10})
      c.push_back({"BM_KMeans/" + std::to_string(k) + "/" + std::to_string(lloyd), "", 0});
  }
  for (int k : kComponents) {
    for (int e : {kShortFit, kLongFit}) {
      const std::string args = std::to_string(k) + "/" + std::to_string(e);
      c.push_back({"BM_EmFixed/" + args, "BM_OpenCvEmFixed/" + args + "/iterations:1", 0});
    }
  }
  return c;
}

base::Status useSklearnBaseline(const std::string& path) {
  auto b = em::readSklearnBaseline(path);
  if (!b) return base::Error{"--sklearn_baseline: " + b.error()};
  sklearn() = std::make_unique<em::SklearnBaseline>(std::move(b).value());
  return base::Ok{};
}

void printEmFooter(std::ostream& out) {
  printLikelihoods(out);
  em::printComparison(out, kComponents, kShortFit, kLongFit, sklearn().get());
}

}  // namespace autochroma::bench
