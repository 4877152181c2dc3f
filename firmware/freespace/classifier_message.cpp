#include "freespace/classifier_message.hpp"

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "freespace/classifier/gmm_classifier.hpp"
#include "freespace/classifier/histogram_classifier.hpp"

namespace autochroma::freespace {
namespace {

models::FreeSpaceModel::Space spaceMessage(FeatureSpace space) {
  switch (space) {
    case FeatureSpace::kRgb:
      return models::FreeSpaceModel::RGB;
    case FeatureSpace::kNormalizedRgb:
      return models::FreeSpaceModel::NORMALIZED_RGB;
    case FeatureSpace::kHueSaturation:
      return models::FreeSpaceModel::HUE_SATURATION;
  }
  return models::FreeSpaceModel::SPACE_UNSPECIFIED;
}

base::Expected<FeatureSpace> spaceOf(models::FreeSpaceModel::Space space) {
  switch (space) {
    case models::FreeSpaceModel::RGB:
      return FeatureSpace::kRgb;
    case models::FreeSpaceModel::NORMALIZED_RGB:
      return FeatureSpace::kNormalizedRgb;
    case models::FreeSpaceModel::HUE_SATURATION:
      return FeatureSpace::kHueSaturation;
    default:
      return base::Error{"space: unknown colour space " + std::to_string(space)};
  }
}

}  // namespace

models::FreeSpaceModel::Classifier classifierMessage(const PixelClassifier& c) {
  models::FreeSpaceModel::Classifier out;
  if (const auto* h = std::get_if<HistogramClassifier>(&c)) {
    out.set_kind(models::FreeSpaceModel::HISTOGRAM);
    out.set_space(spaceMessage(h->space()));
    auto* counts = out.mutable_histogram();
    counts->set_bins_per_channel(static_cast<uint32_t>(h->binsPerChannel()));
    counts->set_total(h->total());
    for (size_t i = 0; i < h->counts().size(); ++i) {
      if (h->counts()[i] == 0) continue;
      counts->add_bin_index(static_cast<uint32_t>(i));
      counts->add_bin_count(h->counts()[i]);
    }
  } else {
    const auto& g = std::get<GmmClassifier>(c);
    out.set_kind(models::FreeSpaceModel::GMM);
    out.set_space(spaceMessage(g.space()));
    auto* m = out.mutable_mixture();
    const GaussianMixture& mix = g.mixture();
    m->set_dims(static_cast<uint32_t>(mix.dims()));
    for (int k = 0; k < mix.components(); ++k) {
      m->add_weights(mix.weights()(k));
      for (int d = 0; d < mix.dims(); ++d)
        m->add_means(mix.means()(d, k));
      const Eigen::MatrixXd& cov = mix.covariances()[static_cast<size_t>(k)];
      for (int r = 0; r < mix.dims(); ++r)
        for (int q = 0; q < mix.dims(); ++q)
          m->add_covariances(cov(r, q));
    }
  }
  return out;
}

base::Expected<PixelClassifier> classifierOf(const models::FreeSpaceModel::Classifier& m,
                                             const std::string& field) {
  auto space = spaceOf(m.space());
  if (!space) return base::Error{field + "." + space.error()};
  if (m.kind() == models::FreeSpaceModel::HISTOGRAM) {
    const auto& h = m.histogram();
    const int bins = static_cast<int>(h.bins_per_channel());
    if (bins < 1 || bins > HistogramClassifier::kMaxBinsPerChannel)
      return base::Error{field + ".histogram.bins_per_channel: " + std::to_string(bins) +
                         " is outside 1..256"};
    if (h.bin_index_size() != h.bin_count_size())
      return base::Error{field + ".histogram: " + std::to_string(h.bin_index_size()) +
                         " bin_index but " + std::to_string(h.bin_count_size()) + " bin_count"};
    size_t cells = 1;
    for (int d = 0; d < histogramDims(space.value()); ++d)
      cells *= static_cast<size_t>(bins);
    std::vector<uint32_t> counts(cells, 0);
    for (int i = 0; i < h.bin_index_size(); ++i) {
      if (h.bin_index(i) >= cells)
        return base::Error{field + ".histogram.bin_index[" + std::to_string(i) +
                           "]: " + std::to_string(h.bin_index(i)) + " beyond " +
                           std::to_string(cells) + " bins"};
      counts[h.bin_index(i)] = h.bin_count(i);
    }
    auto hist = HistogramClassifier::fromCounts(space.value(), bins, std::move(counts));
    if (!hist) return base::Error{field + ".histogram: " + hist.error()};
    return PixelClassifier(std::move(hist).value());
  }
  if (m.kind() == models::FreeSpaceModel::GMM) {
    const auto& mix = m.mixture();
    const int d = static_cast<int>(mix.dims());
    const int k = mix.weights_size();
    if (d < 1 || d > GaussianMixture::kMaxDims)
      return base::Error{field + ".mixture.dims: " + std::to_string(d) + " is outside 1..3"};
    if (mix.means_size() != k * d || mix.covariances_size() != k * d * d)
      return base::Error{field + ".mixture: " + std::to_string(k) + " weights need " +
                         std::to_string(k * d) + " means and " + std::to_string(k * d * d) +
                         " covariance entries, got " + std::to_string(mix.means_size()) + " and " +
                         std::to_string(mix.covariances_size())};
    Eigen::VectorXd weights(k);
    Eigen::MatrixXd means(d, k);
    std::vector<Eigen::MatrixXd> covs(static_cast<size_t>(k), Eigen::MatrixXd(d, d));
    for (int c = 0; c < k; ++c) {
      weights(c) = mix.weights(c);
      for (int r = 0; r < d; ++r)
        means(r, c) = mix.means(c * d + r);
      for (int r = 0; r < d; ++r)
        for (int q = 0; q < d; ++q)
          covs[static_cast<size_t>(c)](r, q) = mix.covariances((c * d + r) * d + q);
    }
    auto gm =
        GaussianMixture::fromParameters(std::move(weights), std::move(means), std::move(covs));
    if (!gm) return base::Error{field + ".mixture." + gm.error()};
    auto g = GmmClassifier::fromMixture(space.value(), std::move(gm).value());
    if (!g) return base::Error{field + ".mixture: " + g.error()};
    return PixelClassifier(std::move(g).value());
  }
  return base::Error{field + ".kind: unknown classifier kind " + std::to_string(m.kind())};
}

}  // namespace autochroma::freespace
