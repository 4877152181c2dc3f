#include "app/run_output.hpp"

#include <google/protobuf/text_format.h>

#include <span>

#include "app/json_writer.hpp"
#include "base/atomic_file.hpp"
#include "vision/color_map_file.hpp"
#include "vision/color_map_picture.hpp"
#include "vision/image_io.hpp"
#include "vision/visualize.hpp"
#include "vision/wire/model_messages.hpp"

namespace autochroma::app {

models::ColorModels modelsMessage(const std::string& world, const std::string& policy,
                                  uint64_t seed, const RunResult& run) {
  models::ColorModels msg;
  msg.set_world(world);
  msg.set_policy(policy);
  msg.set_seed(seed);
  for (size_t c = 0; c < run.colors.size(); ++c) {
    const ColorOutcome& o = run.colors[c];
    models::ColorModel& m = *msg.add_colors();
    m = vision::colorModelMessage(
        run.models[c], {o.name, o.p_value, o.samples, o.valid, o.attempts, o.learnt_at_s});
    // What the colour costs in the map: nothing unless it is valid.
    m.set_storage_bytes(o.storage_bytes);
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
  vision::ColorMapPictureOptions picture;
  picture.title =
      "Colour map learnt in " + world + " (" + policy + ", seed " + std::to_string(seed) + ")";
  if (const auto st = vision::writePng(vision::colorMapPicture(*run.map, picture),
                                       out_dir + "/colormap-slices.png");
      !st)
    return base::Error{st.error()};
  return std::vector<std::string>{"colormap.bin", "models.textproto", "colormap-slices.png"};
}

void colorJsonFields(JsonWriter& json, const ColorOutcome& c) {
  json.field("name", c.name)
      .field("model", c.model)
      .field("p_value", c.p_value)
      .field("valid", c.valid)
      .field("samples", c.samples)
      .field("attempts", c.attempts)
      .field("storage_bytes", c.storage_bytes)
      .field("learnt_at_s", c.learnt_at_s);
}

void firmwareJsonFields(JsonWriter& json, const RunResult& run) {
  const CycleTiming& t = run.timing;
  json.field("interrupted", run.interrupted)
      .field("peak_rss_kib", static_cast<long long>(run.peak_rss_kib));
  json.key("loop")
      .beginObject()
      .field("cycles", static_cast<long long>(t.cycles))
      .field("period_ms", t.period_ms)
      .field("work_p50_ms", t.work_p50_ms)
      .field("work_p99_ms", t.work_p99_ms)
      .field("work_max_ms", t.work_max_ms)
      .field("overruns", static_cast<long long>(t.overruns))
      .field("frames_dropped", static_cast<long long>(t.frames_dropped))
      .endObject();
  json.key("joint_faults").beginArray();
  for (const RunResult::Fault& f : run.joint_faults)
    json.beginObject().field("at_s", f.at_s).field("reason", f.reason).endObject();
  json.endArray();
}

std::string firmwareReportJson(const std::string& world, const std::string& policy, uint64_t seed,
                               const RunResult& run,
                               const std::function<void(JsonWriter&)>& extra) {
  JsonWriter json;
  json.beginObject()
      .field("world", world)
      .field("model", policy)
      .field("seed", static_cast<long long>(seed))
      .field("finished", run.finished)
      .field("robot_time_s", run.sim_time_s)
      .field("wall_time_s", run.wall_time_s)
      .field("frames", static_cast<long long>(run.frames));
  firmwareJsonFields(json, run);
  json.key("colors").beginArray();
  for (const ColorOutcome& c : run.colors) {
    json.beginObject();
    colorJsonFields(json, c);
    json.endObject();
  }
  json.endArray();
  if (extra) extra(json);
  json.endObject();
  return json.str() + "\n";
}

base::Status writeText(const std::string& path, const std::string& text) {
  return base::writeFileAtomically(
      path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace autochroma::app
