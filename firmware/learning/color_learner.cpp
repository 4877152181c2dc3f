#include "learning/color_learner.hpp"

#include <string>

namespace autochroma::learning {

base::Expected<ModelPolicy> parseModelPolicy(std::string_view name) {
  if (name == "gausshist") return ModelPolicy::kGaussHist;
  if (name == "allgauss") return ModelPolicy::kAllGauss;
  if (name == "allhist") return ModelPolicy::kAllHist;
  return base::Error{"'" + std::string(name) + "' is not one of gausshist, allgauss, allhist"};
}

std::string_view modelPolicyName(ModelPolicy policy) {
  switch (policy) {
    case ModelPolicy::kGaussHist:
      return "gausshist";
    case ModelPolicy::kAllGauss:
      return "allgauss";
    case ModelPolicy::kAllHist:
      return "allhist";
  }
  return "?";
}

std::vector<vision::Color3> selectCandidatePixels(std::span<const vision::Color3> region,
                                                  const vision::ColorMap& map,
                                                  std::span<const vision::ColorModel> known,
                                                  const ColorLearnerParams& params) {
  std::vector<vision::Color3> out;
  out.reserve(region.size());
  for (const vision::Color3& px : region) {
    if (map.lookup(px) != vision::kUnlabeled) continue;
    const vision::Vec3 c = vision::toVec3(px);
    bool near_known = false;
    for (const vision::ColorModel& m : known) {
      const auto* g = std::get_if<vision::GaussianModel>(&m);
      if (g != nullptr && g->mahalanobisDistance(c) < params.exclusion_sigmas) {
        near_known = true;
        break;
      }
    }
    if (!near_known) out.push_back(px);
  }
  return out;
}

GoodnessOfFitResult possibleGaussianFit(std::span<const vision::Color3> samples,
                                        const ColorLearnerParams& params, base::Random& rng) {
  if (params.policy != ModelPolicy::kGaussHist) return {};
  return GoodnessOfFit(params.fit).test(samples, rng);
}

bool gaussianFits(const GoodnessOfFitResult& fit, const ColorLearnerParams& params) {
  switch (params.policy) {
    case ModelPolicy::kGaussHist:
      return fit.p_value >= params.p_threshold;
    case ModelPolicy::kAllGauss:
      return true;
    case ModelPolicy::kAllHist:
      return false;
  }
  return false;
}

double recordedPValue(const GoodnessOfFitResult& fit, const ColorLearnerParams& params) {
  return params.policy == ModelPolicy::kGaussHist ? fit.p_value : -1.0;
}

vision::GaussianModel learnGaussParams(std::span<const vision::Color3> samples) {
  vision::GaussianModel g;
  g.add(samples);
  return g;
}

vision::HistogramModel learnHistVals(std::span<const vision::Color3> samples,
                                     const ColorLearnerParams& params) {
  vision::HistogramModel h(params.histogram_bins, params.smoothing);
  addHistVals(h, samples);
  return h;
}

void addHistVals(vision::HistogramModel& histogram, std::span<const vision::Color3> samples) {
  histogram.add(samples);
}

LearnedColor learnColor(std::span<const vision::Color3> samples, const ColorLearnerParams& params,
                        base::Random& rng) {
  LearnedColor learned;
  learned.samples = samples.size();
  if (samples.empty()) return learned;
  learned.fit = possibleGaussianFit(samples, params, rng);
  learned.gaussian_fit = gaussianFits(learned.fit, params);
  if (learned.gaussian_fit) {
    learned.model = learnGaussParams(samples);
  } else {
    learned.model = learnHistVals(samples, params);
  }
  return learned;
}

}  // namespace autochroma::learning
