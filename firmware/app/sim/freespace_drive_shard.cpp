#include "app/sim/freespace_drive_shard.hpp"

#include <cstdlib>
#include <cstring>

#include "app/sim/experiment_record.hpp"

namespace autochroma::app {
namespace {

// A count read into `to`, within 0..max.
template <typename T>
base::Status readCount(RecordReader& r, const char* name, long long max, T* to) {
  const auto v = r.integer(name);
  if (!v) return base::Error{v.error()};
  if (v.value() < 0 || v.value() > max)
    return base::Error{std::string("field '") + name + "': " + std::to_string(v.value()) +
                       " out of range 0.." + std::to_string(max)};
  *to = static_cast<T>(v.value());
  return base::Ok{};
}

}  // namespace

std::string driveRecord(const DriveRecord& d) {
  const DriveTrial& t = d.trial;
  RecordWriter w;
  w.text("robot", freespace::drive::toString(t.sensing))
      .integer("seed", static_cast<long long>(t.seed))
      .integer("route", t.route)
      .flag("ok", d.ok)
      .text("error", d.error)
      .flag("learnt", d.learnt)
      .number("learnt_f", d.learnt_f)
      .text("world", t.world)
      .integer("waypoints", static_cast<long long>(t.run.waypoints))
      .integer("reached", static_cast<long long>(t.run.reached))
      .integer("given_up", static_cast<long long>(t.run.given_up))
      .integer("reached_blocked", static_cast<long long>(t.run.reached_blocked))
      .flag("completed", t.run.completed)
      .number("time_s", t.run.time_s)
      .number("wall_s", t.run.wall_time_s)
      .integer("views_fused", t.run.stats.views_fused)
      .integer("scans_used", t.run.stats.scans_used)
      .integer("cycles", t.run.stats.cycles)
      .integer("cycles_turning", t.run.stats.cycles_turning)
      .integer("bumps_felt", t.run.stats.bumps_felt)
      .integer("collisions", t.collisions)
      .number("contact_s", t.contact_s)
      .number("min_clearance_m", t.min_clearance_m)
      .number("median_clearance_m", t.median_clearance_m)
      .number("travelled_m", t.travelled_m)
      .integer("visited", static_cast<long long>(t.visited))
      .text("picture", d.picture);
  return w.line();
}

base::Expected<DriveRecord> parseDriveRecord(const std::string& fields) {
  RecordReader r(fields);
  DriveRecord d;
  DriveTrial& t = d.trial;
  std::string robot;
  AUTOCHROMA_READ(text("robot"), robot);
  const auto sensing = freespace::drive::parseSensing(robot);
  if (!sensing) return base::Error{"field 'robot': " + sensing.error()};
  t.sensing = sensing.value();
  constexpr long long kMany = 1000000000;
  if (auto s = readCount(r, "seed", kMany, &t.seed); !s) return base::Error{s.error()};
  if (auto s = readCount(r, "route", 100000, &t.route); !s) return base::Error{s.error()};
  AUTOCHROMA_READ(flag("ok"), d.ok);
  AUTOCHROMA_READ(text("error"), d.error);
  AUTOCHROMA_READ(flag("learnt"), d.learnt);
  AUTOCHROMA_READ(number("learnt_f"), d.learnt_f);
  AUTOCHROMA_READ(text("world"), t.world);
  for (auto [name, to] :
       {std::pair{"waypoints", &t.run.waypoints}, std::pair{"reached", &t.run.reached},
        std::pair{"given_up", &t.run.given_up},
        std::pair{"reached_blocked", &t.run.reached_blocked}})
    if (auto s = readCount(r, name, 100000, to); !s) return base::Error{s.error()};
  AUTOCHROMA_READ(flag("completed"), t.run.completed);
  AUTOCHROMA_READ(number("time_s"), t.run.time_s);
  AUTOCHROMA_READ(number("wall_s"), t.run.wall_time_s);
  auto& st = t.run.stats;
  for (auto [name, to] :
       {std::pair{"views_fused", &st.views_fused}, std::pair{"scans_used", &st.scans_used},
        std::pair{"cycles", &st.cycles}, std::pair{"cycles_turning", &st.cycles_turning},
        std::pair{"bumps_felt", &st.bumps_felt}})
    if (auto s = readCount(r, name, kMany, to); !s) return base::Error{s.error()};
  if (auto s = readCount(r, "collisions", kMany, &t.collisions); !s) return base::Error{s.error()};
  AUTOCHROMA_READ(number("contact_s"), t.contact_s);
  AUTOCHROMA_READ(number("min_clearance_m"), t.min_clearance_m);
  AUTOCHROMA_READ(number("median_clearance_m"), t.median_clearance_m);
  AUTOCHROMA_READ(number("travelled_m"), t.travelled_m);
  if (auto s = readCount(r, "visited", 100000, &t.visited); !s) return base::Error{s.error()};
  AUTOCHROMA_READ(text("picture"), d.picture);
  if (auto s = r.finish(); !s) return base::Error{s.error()};
  if (t.run.reached > t.run.waypoints || t.visited > t.run.waypoints)
    return base::Error{"field 'reached' or 'visited': more than the route's " +
                       std::to_string(t.run.waypoints) + " waypoints"};
  return d;
}

std::vector<std::pair<std::string, std::string>> drivePlanSettings(const DrivePlan& p) {
  return {{"seeds", std::to_string(p.seeds)},
          {"world", p.world},
          {"world-digest", p.world_digest},
          {"max-time", exactNumber(p.max_time_s)},
          {"legs-per-route", std::to_string(p.legs_per_route)},
          {"routes", std::to_string(p.routes)},
          {"route-metres", exactNumber(p.route_m)}};
}

base::Expected<DrivePlan> drivePlanFromSettings(const std::vector<ShardSetting>& settings) {
  static const char* const kKeys[] = {"seeds",          "world",  "world-digest", "max-time",
                                      "legs-per-route", "routes", "route-metres"};
  constexpr size_t kCount = sizeof kKeys / sizeof kKeys[0];
  const auto at = [&](size_t i) {
    return settings[i].path + ":" + std::to_string(settings[i].line) + ": ";
  };
  for (size_t i = 0; i < kCount; ++i) {
    if (i >= settings.size())
      return base::Error{(settings.empty() ? std::string() : at(settings.size() - 1)) +
                         "setting '" + kKeys[i] + "' expected after this line"};
    if (settings[i].key != kKeys[i])
      return base::Error{at(i) + "setting '" + kKeys[i] + "' expected, found '" + settings[i].key +
                         "'"};
  }
  if (settings.size() > kCount)
    return base::Error{at(kCount) + "setting '" + settings[kCount].key + "' unexpected"};
  const auto positive = [&](size_t i, int max) -> base::Expected<int> {
    const int v = std::atoi(settings[i].value.c_str());
    if (v < 1 || v > max || std::to_string(v) != settings[i].value)
      return base::Error{at(i) + settings[i].key + ": '" + settings[i].value +
                         "' is not an integer 1.." + std::to_string(max)};
    return v;
  };
  DrivePlan p;
  const auto seeds = positive(0, 1000);
  if (!seeds) return base::Error{seeds.error()};
  p.seeds = seeds.value();
  p.world = settings[1].value;
  if (p.world.empty()) return base::Error{at(1) + "world: no name"};
  p.world_digest = settings[2].value;
  const auto max_time = parseExactNumber(settings[3].value);
  if (!max_time || !(max_time.value() > 0.0))
    return base::Error{at(3) + "max-time: '" + settings[3].value + "' is not a positive number"};
  p.max_time_s = max_time.value();
  const auto legs = positive(4, 1000);
  if (!legs) return base::Error{legs.error()};
  p.legs_per_route = legs.value();
  const auto routes = positive(5, 100000);
  if (!routes) return base::Error{routes.error()};
  p.routes = routes.value();
  const auto metres = parseExactNumber(settings[6].value);
  if (!metres || !(metres.value() >= 0.0))
    return base::Error{at(6) + "route-metres: '" + settings[6].value + "' is not a length"};
  p.route_m = metres.value();
  return p;
}

std::string panelPpm(const cv::Mat& panel) {
  std::string out =
      "P6\n" + std::to_string(panel.cols) + " " + std::to_string(panel.rows) + "\n255\n";
  const size_t row_bytes = static_cast<size_t>(panel.cols) * 3;
  for (int y = 0; y < panel.rows; ++y)
    out.append(reinterpret_cast<const char*>(panel.ptr<uint8_t>(y)), row_bytes);
  return out;
}

base::Expected<cv::Mat> parsePanelPpm(const std::string& bytes) {
  // "P6\nW H\n255\n" exactly as panelPpm writes it.
  size_t at = 0;
  const auto bad = [&](const std::string& what) {
    return base::Error{"panel: " + what + " at byte " + std::to_string(at)};
  };
  if (bytes.compare(0, 3, "P6\n") != 0) return bad("not a binary PPM ('P6')");
  at = 3;
  long dims[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const size_t start = at;
    while (at < bytes.size() && bytes[at] >= '0' && bytes[at] <= '9' && at - start < 6)
      dims[i] = dims[i] * 10 + (bytes[at++] - '0');
    if (at == start || dims[i] < 1 || dims[i] > 20000) return bad("a bad width or height");
    if (at >= bytes.size() || bytes[at] != (i == 0 ? ' ' : '\n')) return bad("a bad separator");
    ++at;
  }
  if (bytes.compare(at, 4, "255\n") != 0) return bad("maximum value other than 255");
  at += 4;
  const size_t need = static_cast<size_t>(dims[0]) * static_cast<size_t>(dims[1]) * 3;
  if (bytes.size() - at != need)
    return bad(std::to_string(bytes.size() - at) + " bytes of pixels, not " + std::to_string(need));
  cv::Mat panel(static_cast<int>(dims[1]), static_cast<int>(dims[0]), CV_8UC3);
  const size_t row_bytes = static_cast<size_t>(dims[0]) * 3;
  for (int y = 0; y < panel.rows; ++y)
    std::memcpy(panel.ptr<uint8_t>(y), bytes.data() + at + static_cast<size_t>(y) * row_bytes,
                row_bytes);
  return panel;
}

}  // namespace autochroma::app
