#include "groundstation/dashboard_panes.hpp"

#include <algorithm>
#include <cmath>

#include "groundstation/map_health_view.hpp"
#include "groundstation/pictures.hpp"
#include "groundstation/text_layout.hpp"

namespace autochroma::groundstation {

double secondsSince(const VehicleState& v, int64_t now_us) {
  if (!v.link.last_heard_us) return -1.0;
  return static_cast<double>(now_us - *v.link.last_heard_us) * 1e-6;
}

void drawHeader(Canvas& c, Session& s, Rect r) {
  const VehicleState& v = s.state();
  c.fill(r.y, r.x, r.w, Tone::kHeader);
  std::string head = " autochroma-gs  ";
  head += v.sysid ? format("vehicle %u (comp %u)", *v.sysid, v.compid.value_or(0))
                  : std::string("waiting for a vehicle");
  if (s.fleet().vehicles().size() > 1)
    head += format(" [%d of %zu]", s.selectedIndex() + 1, s.fleet().vehicles().size());
  head += "  " + s.describe();
  if (s.signing()) head += "  [signed]";
  c.text(r.y, r.x, head, r.w, Tone::kHeader);
  if (v.link.lost) {
    const std::string banner = format(" LINK LOST %.1f s ", secondsSince(v, s.nowUs()));
    c.text(r.y, r.x + r.w - displayWidth(banner), banner, r.w, Tone::kBanner);
  }
}

void drawStateLine(Canvas& c, const VehicleState& v, int64_t now_us, Rect r) {
  if (v.state_path.empty()) {
    c.text(r.y, r.x, "State: (no status yet)", r.w, Tone::kDim);
    return;
  }
  // Status comes at 2 Hz: carry time in state on between them, on our clock.
  double t = v.time_in_state_s;
  if (!v.link.lost && v.status_received_us > 0)
    t += static_cast<double>(now_us - v.status_received_us) * 1e-6;
  c.text(r.y, r.x, "State: ", r.w, Tone::kBold);
  const std::string path = prettyPath(v.state_path);
  c.text(r.y, r.x + 7, path, r.w - 7, Tone::kGood);
  std::string rest = format("  %.1f s in state", t);
  if (v.status.color_count() > 0) {
    rest += format("  colours %u/%u", v.status.colors_learnt(), v.status.color_count());
    if (!v.status.color().empty()) rest += "  learning " + v.status.color();
  }
  // The loop's budget: work per frame and the frames it overran.
  if (v.status.work_max_ms() > 0) {
    rest += format("  work p50 %.1f p99 %.1f ms", v.status.work_p50_ms(), v.status.work_p99_ms());
    if (v.status.overruns() > 0) rest += format("  %u overruns", v.status.overruns());
  }
  c.text(r.y, r.x + 7 + displayWidth(path), rest, r.w - 7 - displayWidth(path));
}

void drawColors(Canvas& c, const VehicleState& v, int selected, Rect r) {
  // The detail column gives way first on a narrow terminal.
  const int dw = std::clamp(r.w - 44, 8, 22);
  c.text(r.y, r.x,
         format("%-2s %-10s %-9s %-*s %7s %5s %s", "", "colour", "model", dw,
                fitWidth("mean/sigma | occupancy", dw).c_str(), "samples", "p", "valid"),
         r.w, Tone::kBold);
  if (v.colors.empty()) {
    c.text(r.y + 1, r.x, "   (no colour models yet)", r.w, Tone::kDim);
    return;
  }
  for (int i = 0; i < static_cast<int>(v.colors.size()) && i + 1 < r.h; ++i) {
    const models::ColorModel& m = v.colors[static_cast<size_t>(i)].model;
    std::string type = "none", detail = "-";
    if (m.type() == models::GAUSSIAN && m.gaussian().mean_size() == 3) {
      type = "gaussian";
      const auto& g = m.gaussian();
      detail = format("%3.0f %3.0f %3.0f/%.0f %.0f %.0f", g.mean(0), g.mean(1), g.mean(2),
                      std::sqrt(g.variance_size() > 0 ? g.variance(0) : 0),
                      std::sqrt(g.variance_size() > 1 ? g.variance(1) : 0),
                      std::sqrt(g.variance_size() > 2 ? g.variance(2) : 0));
    } else if (m.type() == models::HISTOGRAM) {
      type = "histogram";
      const auto& h = m.histogram();
      double cells = 1;
      for (const uint32_t b : h.bins())
        cells *= b;
      detail = format("%d bins %.2f%%", h.bin_index_size(),
                      cells > 0 ? 100.0 * h.bin_index_size() / cells : 0.0);
    }
    const std::string p = m.p_value() < 0 ? std::string("-") : format("%.2f", m.p_value());
    const std::string line =
        format("%-2s %-10s %-9s %-*s %7llu %5s %s", i == selected ? ">" : "",
               fitWidth(m.name(), 10).c_str(), type.c_str(), dw, fitWidth(detail, dw).c_str(),
               static_cast<unsigned long long>(m.samples()), p.c_str(), m.valid() ? "yes" : "no");
    c.text(r.y + 1 + i, r.x, line, r.w,
           i == selected ? Tone::kSelected : (m.valid() ? Tone::kGood : Tone::kNormal));
  }
}

void drawMapHealth(Canvas& c, const VehicleState& v, Rect r) {
  if (!v.map_health || r.h < 1) return;
  const telemetry::MapHealth& h = *v.map_health;
  c.text(r.y, r.x, mapHealthHeading(h), r.w, h.auto_relearn() ? Tone::kBold : Tone::kWarn);
  int y = r.y + 1;
  if (const auto alarm = mapHealthAlarm(h); alarm && y < r.y + r.h) {
    c.fill(y, r.x, r.w, Tone::kBanner);
    c.text(y, r.x, *alarm, r.w, Tone::kBanner);
    ++y;
  }
  for (const telemetry::MapHealth::Color& color : h.colors()) {
    if (y >= r.y + r.h) break;
    const Tone tone = color.state() == telemetry::MapHealth::FAILED    ? Tone::kBad
                      : color.state() == telemetry::MapHealth::SUSPECT ? Tone::kWarn
                      : color.state() == telemetry::MapHealth::HEALTHY ? Tone::kGood
                                                                       : Tone::kDim;
    c.text(y++, r.x, "   " + mapHealthRow(color), r.w, tone);
  }
}

void drawTransitions(Canvas& c, const VehicleState& v, Rect r) {
  c.text(r.y, r.x, "Last transitions", r.w, Tone::kBold);
  const int rows = r.h - 1;
  const int n = static_cast<int>(v.transitions.size());
  for (int i = 0; i < rows && i < n; ++i) {
    const TransitionRow& t = v.transitions[static_cast<size_t>(n - 1 - i)];
    c.text(
        r.y + 1 + i, r.x,
        format("%7.1f s  %s -> %s  (%s)", t.time_s, t.from.c_str(), t.to.c_str(), t.event.c_str()),
        r.w, i == 0 ? Tone::kNormal : Tone::kDim);
  }
}

void drawPose(Canvas& c, const VehicleState& v, Rect r) {
  if (!v.pose) {
    c.text(r.y, r.x, "Pose: (none yet)", r.w, Tone::kDim);
    return;
  }
  const auto& p = *v.pose;
  std::string s = format("Pose: x %.2f m  y %.2f m  theta %.1f deg", p.x_m(), p.y_m(),
                         p.theta_rad() * 180.0 / 3.141592653589793);
  if (p.particle_spread_m() >= 0) s += format("  spread %.2f m", p.particle_spread_m());
  c.text(r.y, r.x, s, r.w);
}

void drawLinkHealth(Canvas& c, const VehicleState& v, int64_t now_us, Rect r) {
  const LinkHealth& l = v.link;
  c.text(r.y, r.x, "Link", r.w, Tone::kBold);
  const double since = secondsSince(v, now_us);
  c.text(r.y, r.x + 5,
         l.lost
             ? format("LOST %.1f s", since)
             : (since < 0 ? std::string("no frames yet") : format("ok, heard %.1f s ago", since)),
         r.w - 5, l.lost ? Tone::kBad : (since < 0 ? Tone::kDim : Tone::kGood));
  c.text(r.y + 1, r.x,
         format("%s  %.0f frames/s  loss %.1f %%", bytesRate(l.bytes_per_s).c_str(), l.frames_per_s,
                l.loss_percent),
         r.w, l.loss_percent > 5 ? Tone::kWarn : Tone::kNormal);
  c.text(r.y + 2, r.x,
         format("frames %llu lost %llu  crc err %llu", static_cast<unsigned long long>(l.frames),
                static_cast<unsigned long long>(l.frames_lost),
                static_cast<unsigned long long>(l.crc_errors)),
         r.w);
  c.text(
      r.y + 3, r.x,
      format("bad sig %llu  dropped chunks %llu", static_cast<unsigned long long>(l.bad_signatures),
             static_cast<unsigned long long>(l.dropped_chunks)),
      r.w, l.bad_signatures + l.dropped_chunks > 0 ? Tone::kWarn : Tone::kNormal);
}

int vehicleListLines(const Session& s) {
  return 1 + std::max<int>(1, static_cast<int>(s.fleet().vehicles().size()));
}

void drawVehicles(Canvas& c, Session& s, Rect r) {
  const auto& all = s.fleet().vehicles();
  c.text(r.y, r.x, all.size() > 1 ? "Vehicles (Tab or 1-9 selects)" : "Vehicles", r.w, Tone::kBold);
  if (all.empty()) {
    c.text(r.y + 1, r.x, "  (none heard yet)", r.w, Tone::kDim);
    return;
  }
  const int chosen = s.selectedIndex();
  const int64_t now = s.nowUs();
  for (int i = 0; i < static_cast<int>(all.size()) && i + 1 < r.h; ++i) {
    const VehicleState& v = all[static_cast<size_t>(i)]->state();
    const std::string path = v.state_path.empty() ? "-" : v.state_path;
    const std::string leaf =
        path.substr(path.rfind('>') == std::string::npos ? 0 : path.rfind('>') + 2);
    const double since = secondsSince(v, now);
    const std::string health =
        v.link.lost ? format("LOST %.0fs", since)
                    : format("%.1fs %.0f%%", std::max(0.0, since), v.link.loss_percent);
    const std::string line =
        format("%s%d sys %-3u %-11s %u/%u %s", i == chosen ? ">" : " ", i + 1,
               all[static_cast<size_t>(i)]->sysid(), fitWidth(leaf, 11).c_str(),
               v.status.colors_learnt(), v.status.color_count(), health.c_str());
    const Tone tone = i == chosen ? Tone::kSelected : v.link.lost ? Tone::kBad : Tone::kNormal;
    c.text(r.y + 1 + i, r.x, line, r.w, tone);
  }
}

void drawPictures(Canvas& c, const VehicleState& v, Rect r) {
  if (r.h < 3 || r.w < 10) return;
  const int half = (r.w - 1) / 2;
  c.text(r.y, r.x, "Segmented", half, Tone::kBold);
  c.text(r.y, r.x + half + 1, "Free space", half, Tone::kBold);
  if (auto image = thumbnailImage(v)) {
    c.picture(toHalfBlocks(*image, half, r.h - 1), r.y + 1, r.x);
  } else {
    c.text(r.y + 1, r.x, "(no thumbnail)", half, Tone::kDim);
  }
  if (auto image = freeSpaceImage(v)) {
    c.picture(toHalfBlocks(*image, half, r.h - 1), r.y + 1, r.x + half + 1);
  } else {
    c.text(r.y + 1, r.x + half + 1, "(no map)", half, Tone::kDim);
  }
}

void drawLog(Canvas& c, const VehicleState& v, Rect r) {
  c.text(r.y, r.x, "Log (STATUSTEXT and events)", r.w, Tone::kBold);
  const int rows = r.h - 1;
  const int n = static_cast<int>(v.log.size());
  const int first = std::max(0, n - rows);
  for (int i = first; i < n; ++i) {
    const LogLine& line = v.log[static_cast<size_t>(i)];
    const Tone tone = line.severity <= 3   ? Tone::kBad
                      : line.severity <= 4 ? Tone::kWarn
                                           : Tone::kNormal;
    c.text(r.y + 1 + (i - first), r.x, line.text, r.w, tone);
  }
}

void drawCommandLine(Canvas& c, Session& s, const std::string& notice, Rect r) {
  std::string line;
  Tone tone = Tone::kDim;
  if (s.commands() != nullptr && !s.commands()->history().empty()) {
    const CommandRecord& cmd = s.commands()->history().back();
    switch (cmd.phase) {
      case CommandRecord::Phase::kPending:
        line = format("%s: sent (try %d), waiting for ACK", cmd.label.c_str(), cmd.attempts);
        tone = Tone::kWarn;
        break;
      case CommandRecord::Phase::kAcked:
        line = format("%s: ACK %s", cmd.label.c_str(), mavResultName(cmd.result));
        tone = cmd.result == 0 ? Tone::kGood : Tone::kBad;
        break;
      case CommandRecord::Phase::kTimedOut:
        line = format("%s: no ACK after %d tries", cmd.label.c_str(), cmd.attempts);
        tone = Tone::kBad;
        break;
    }
  }
  if (!notice.empty()) {
    line = notice;
    tone = Tone::kWarn;
  }
  const std::string keys =
      s.replay() ? "space pause  +/- speed  </> seek  P params  h help  q quit"
                 : "Tab vehicle s start p pause r resume a abort l/L relearn w save P params "
                   "h help q quit";
  c.text(r.y, r.x, line, r.w, tone);
  const int kx = std::max(displayWidth(line) + 2, r.w - displayWidth(keys));
  c.text(r.y, r.x + kx, keys, r.w - kx, Tone::kDim);
}

}  // namespace autochroma::groundstation
