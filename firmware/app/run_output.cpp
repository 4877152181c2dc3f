#include "app/run_output.hpp"

#include <google/protobuf/text_format.h>

#include <span>

#include "base/atomic_file.hpp"
#include "vision/color_map_file.hpp"
#include "vision/image_io.hpp"
#include "vision/visualize.hpp"

namespace autochroma::app {
namespace {

void fillModel(const vision::ColorModel& m, models::ColorModel& out) {
  if (const auto* g = std::get_if<vision::GaussianModel>(&m)) {
    out.set_type(models::GAUSSIAN);
    const vision::Vec3 var = g->variance();
    for (int c = 0; c < 3; ++c) {
      out.mutable_gaussian()->add_mean(g->mean()[c]);
      out.mutable_gaussian()->add_variance(var[c]);
    }
  } else if (const auto* h = std::get_if<vision::HistogramModel>(&m)) {
    out.set_type(models::HISTOGRAM);
    models::Histogram& hist = *out.mutable_histogram();
    for (uint16_t b : h->bins())
      hist.add_bins(b);
    hist.set_total(h->total());
    hist.set_smoothed(h->smoothing() != vision::HistogramSmoothing::kNone);
    h->forEachBin([&](const vision::HistogramModel::Bin& bin) {
      hist.add_bin_index(bin.index);
      hist.add_bin_count(bin.count);
    });
  } else {
    out.set_type(models::NONE);
  }
}

}  // namespace

models::ColorModels modelsMessage(const std::string& world, const std::string& policy,
                                  uint64_t seed, const RunResult& run) {
  models::ColorModels msg;
  msg.set_world(world);
  msg.set_policy(policy);
  msg.set_seed(seed);
  for (size_t c = 0; c < run.colors.size(); ++c) {
    const ColorOutcome& o = run.colors[c];
    models::ColorModel& m = *msg.add_colors();
    m.set_name(o.name);
    fillModel(run.models[c], m);
    m.set_samples(o.samples);
    m.set_p_value(o.p_value);
    m.set_storage_bytes(o.storage_bytes);
    m.set_valid(o.valid);
    m.set_attempts(o.attempts);
    m.set_learnt_at_s(o.learnt_at_s);
  }
  return msg;
}

base::Expected<std::vector<std::string>> writeRunOutputs(const std::string& out_dir,
                                                         const std::string& world,
                                                         const std::string& policy, uint64_t seed,
                                                         const RunResult& run) {
  if (const auto saved = vision::saveColorMap(*run.map, out_dir + "/colormap.bin"); !saved)
    return base::Error{saved.error()};
  std::string models_text;
  google::protobuf::TextFormat::Printer printer;
  printer.SetUseShortRepeatedPrimitives(true);
  printer.PrintToString(modelsMessage(world, policy, seed, run), &models_text);
  if (const auto st = writeText(out_dir + "/models.textproto", models_text); !st)
    return base::Error{st.error()};
  if (const auto st =
          vision::writePng(vision::colorMapSlices(*run.map), out_dir + "/colormap-slices.png");
      !st)
    return base::Error{st.error()};
  return std::vector<std::string>{"colormap.bin", "models.textproto", "colormap-slices.png"};
}

base::Status writeText(const std::string& path, const std::string& text) {
  return base::writeFileAtomically(
      path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace autochroma::app
