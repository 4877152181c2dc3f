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

LearnedColor learnColor(std::span<const vision::Color3> samples, const ColorLearnerParams& params,
                        base::Random& rng) {
  LearnedColor learned;
  learned.samples = samples.size();
  if (samples.empty()) return learned;
  if (params.policy == ModelPolicy::kGaussHist) {
    GoodnessOfFit gof(params.fit);
    learned.fit = gof.test(samples, rng);
    learned.gaussian_fit = learned.fit.p_value >= params.p_threshold;
  } else {
    learned.gaussian_fit = params.policy == ModelPolicy::kAllGauss;
  }
  if (learned.gaussian_fit) {
    vision::GaussianModel g;
    g.add(samples);
    learned.model = g;
  } else {
    vision::HistogramModel h(params.histogram_bins, params.smoothing);
    h.add(samples);
    learned.model = std::move(h);
  }
  return learned;
}

}  // namespace autochroma::learning
