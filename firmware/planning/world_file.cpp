#include "planning/world_file.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "util/atomic_file.hpp"

namespace autochroma::planning {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Keeps the first error protobuf's parser reports, with 1-based positions.
class FirstError : public google::protobuf::io::ErrorCollector {
 public:
  explicit FirstError(const std::string& source) : source_(source) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!message_.empty()) return;
    message_ = source_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " +
               message;
  }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::string message_;
};

bool validName(const std::string& s) {
  if (s.empty() || s.size() > 63) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string objectName(int i, const world::Object& o) {
  return "objects[" + std::to_string(i) + "] \"" + o.label() + "\"";
}

// The first semantic problem, or "".
std::string validate(const world::World& w) {
  if (w.colors().empty()) return "colors: at least one colour is needed";
  std::set<std::string> colors;
  for (int i = 0; i < w.colors_size(); ++i) {
    const std::string& c = w.colors(i);
    if (!validName(c))
      return "colors[" + std::to_string(i) + "] \"" + c + "\": not a name of [a-z0-9_-]";
    if (!colors.insert(c).second)
      return "colors[" + std::to_string(i) + "] \"" + c + "\": repeated";
  }
  const world::Field& f = w.field();
  if (!(f.x_min_m() < f.x_max_m()) || !(f.y_min_m() < f.y_max_m())) {
    return "field: x_min_m < x_max_m and y_min_m < y_max_m are required";
  }
  std::set<std::string> labels;
  for (int i = 0; i < w.objects_size(); ++i) {
    const world::Object& o = w.objects(i);
    const std::string at = objectName(i, o);
    if (o.label().empty()) return "objects[" + std::to_string(i) + "]: label is missing";
    if (!labels.insert(o.label()).second) return at + ": label repeated";
    if (!colors.count(o.color())) return at + ": color \"" + o.color() + "\" is not one of colors";
    if (o.geometry() == world::GEOMETRY_UNSPECIFIED) return at + ": geometry is missing";
    if (!(o.width_m() > 0) || !(o.height_m() > 0) || o.depth_m() < 0) {
      return at + ": width_m and height_m must be > 0, depth_m >= 0";
    }
    for (const std::string& need : o.needs()) {
      if (!colors.count(need)) return at + ": needs \"" + need + "\", which is not one of colors";
      if (need == o.color()) return at + ": needs its own colour";
    }
  }
  const world::Pose2& s = w.start();
  if (s.x_m() < f.x_min_m() || s.x_m() > f.x_max_m() || s.y_m() < f.y_min_m() ||
      s.y_m() > f.y_max_m()) {
    return "start: outside the field";
  }
  const world::Camera& c = w.camera();
  if (c.width_px() < 0 || c.height_px() < 0 || c.fov_horizontal_deg() < 0 ||
      c.fov_horizontal_deg() >= 180 || c.fov_vertical_deg() < 0 || c.fov_vertical_deg() >= 180 ||
      c.frame_rate_hz() < 0 || c.height_m() < 0) {
    return "camera: sizes, rates and heights must be >= 0 and FOVs below 180 degrees";
  }
  for (int i = 0; i < w.sim().appearance_size(); ++i) {
    const world::Appearance& a = w.sim().appearance(i);
    if (!labels.count(a.object())) {
      return "sim.appearance[" + std::to_string(i) + "]: object \"" + a.object() + "\" is unknown";
    }
  }
  return "";
}

}  // namespace

util::Expected<world::World> parseWorld(std::string_view text, const std::string& source) {
  world::World w;
  FirstError errors(source);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  const std::string owned(text);
  if (!parser.ParseFromString(owned, &w)) {
    return util::Error{errors.message().empty() ? source + ": not a World in text format"
                                                : errors.message()};
  }
  if (const std::string problem = validate(w); !problem.empty()) {
    return util::Error{source + ": " + problem};
  }
  return w;
}

util::Expected<world::World> loadWorld(const std::string& path) {
  const auto text = util::readFile(path);
  if (!text) return util::Error{text.error()};
  return parseWorld(text.value(), path);
}

WorldModel toWorldModel(const world::World& w) {
  WorldModel model;
  model.colors.assign(w.colors().begin(), w.colors().end());
  model.bounds = {w.field().x_min_m(), w.field().x_max_m(), w.field().y_min_m(),
                  w.field().y_max_m()};
  const auto index = [&](const std::string& color) {
    for (size_t i = 0; i < model.colors.size(); ++i) {
      if (model.colors[i] == color) return static_cast<ColorIndex>(i);
    }
    return ColorIndex{-1};
  };
  for (const world::Object& o : w.objects()) {
    if (o.not_a_candidate()) continue;
    CandidateRegion r;
    r.object = o.label();
    r.color = index(o.color());
    r.x_m = o.position().x_m();
    r.y_m = o.position().y_m();
    r.z_m = o.position().z_m();
    r.width_m = o.width_m();
    r.height_m = o.height_m();
    for (const std::string& need : o.needs())
      r.needs.push_back(index(need));
    model.regions.push_back(std::move(r));
  }
  return model;
}

hal::Pose2D startPose(const world::World& w) {
  return {w.start().x_m(), w.start().y_m(), w.start().theta_deg() * kDegToRad};
}

hal::CameraIntrinsics cameraIntrinsics(const world::World& w) {
  hal::CameraIntrinsics c;  // ERS-7 defaults
  const world::Camera& f = w.camera();
  if (f.width_px() > 0) c.width_px = f.width_px();
  if (f.height_px() > 0) c.height_px = f.height_px();
  if (f.fov_horizontal_deg() > 0) c.fov_horizontal_rad = f.fov_horizontal_deg() * kDegToRad;
  if (f.fov_vertical_deg() > 0) c.fov_vertical_rad = f.fov_vertical_deg() * kDegToRad;
  if (f.frame_rate_hz() > 0) c.frame_rate_hz = f.frame_rate_hz();
  return c;
}

double cameraHeight(const world::World& w) {
  return w.camera().height_m() > 0 ? w.camera().height_m() : 0.18;
}

}  // namespace autochroma::planning
