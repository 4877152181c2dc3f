#include "vision/wire/model_messages.hpp"

#include <vector>

#include "base/crc32.hpp"

namespace autochroma::vision {

models::ColorModel colorModelMessage(const ColorModel& model, const ColorModelFacts& facts) {
  models::ColorModel m;
  m.set_name(facts.name);
  m.set_samples(facts.samples);
  m.set_p_value(facts.p_value);
  m.set_valid(facts.valid);
  m.set_attempts(facts.attempts);
  m.set_learnt_at_s(facts.learnt_at_s);
  m.set_storage_bytes(storageBytes(model));
  if (const auto* g = std::get_if<GaussianModel>(&model)) {
    m.set_type(models::GAUSSIAN);
    const Vec3 variance = g->variance();
    for (size_t k = 0; k < 3; ++k) {
      m.mutable_gaussian()->add_mean(g->mean()[k]);
      m.mutable_gaussian()->add_variance(variance[k]);
    }
  } else if (const auto* h = std::get_if<HistogramModel>(&model)) {
    m.set_type(models::HISTOGRAM);
    models::Histogram* out = m.mutable_histogram();
    for (uint16_t b : h->bins())
      out->add_bins(b);
    out->set_total(h->total());
    out->set_smoothed(h->smoothing() != HistogramSmoothing::kNone);
    h->forEachBin([out](const HistogramModel::Bin& bin) {
      out->add_bin_index(bin.index);
      out->add_bin_count(bin.count);
    });
  } else {
    m.set_type(models::NONE);
  }
  return m;
}

base::Expected<ColorModel> colorModelFromMessage(const models::ColorModel& message) {
  const std::string where = "ColorModel '" + message.name() + "': ";
  switch (message.type()) {
    case models::GAUSSIAN: {
      const models::Gaussian& g = message.gaussian();
      if (g.mean_size() != 3 || g.variance_size() != 3)
        return base::Error{where + "gaussian.mean and gaussian.variance need 3 values each"};
      return ColorModel{GaussianModel::fromParameters({g.mean(0), g.mean(1), g.mean(2)},
                                                      {g.variance(0), g.variance(1), g.variance(2)},
                                                      message.samples())};
    }
    case models::HISTOGRAM: {
      const models::Histogram& h = message.histogram();
      if (h.bins_size() != 3) return base::Error{where + "histogram.bins needs 3 values"};
      if (h.bin_index_size() != h.bin_count_size())
        return base::Error{where + "histogram.bin_index and bin_count differ in length"};
      std::array<uint16_t, 3> bins{};
      for (int k = 0; k < 3; ++k) {
        if (h.bins(k) < 1 || h.bins(k) > 256)
          return base::Error{where + "histogram.bins[" + std::to_string(k) + "] outside 1..256"};
        bins[static_cast<size_t>(k)] = static_cast<uint16_t>(h.bins(k));
      }
      std::vector<HistogramModel::Bin> occupied;
      occupied.reserve(static_cast<size_t>(h.bin_index_size()));
      for (int i = 0; i < h.bin_index_size(); ++i)
        occupied.push_back({h.bin_index(i), h.bin_count(i)});
      auto model = HistogramModel::fromBins(
          bins, h.smoothed() ? HistogramSmoothing::kBinomial : HistogramSmoothing::kNone, occupied);
      if (!model) return base::Error{where + model.error()};
      return ColorModel{std::move(model).value()};
    }
    default:
      return ColorModel{};
  }
}

telemetry::ColorMapDigest colorMapDigest(const ColorMap& map, uint32_t version) {
  telemetry::ColorMapDigest d;
  d.set_version(version);
  const auto cells = map.cells();
  d.set_crc32(base::crc32({cells.data(), cells.size()}));
  d.set_cell_count(static_cast<uint32_t>(cells.size()));
  std::vector<uint32_t> per_color(static_cast<size_t>(map.colorCount()), 0);
  uint32_t unlabeled = 0;
  for (const Label label : cells) {
    if (label < per_color.size()) {
      ++per_color[label];
    } else {
      ++unlabeled;
    }
  }
  for (uint32_t n : per_color)
    d.add_cells_per_color(n);
  d.set_unlabeled_cells(unlabeled);
  for (const std::string& name : map.colorNames())
    d.add_color_names(name);
  return d;
}

}  // namespace autochroma::vision
