#include "groundstation/map_health_view.hpp"

#include <cmath>

#include "groundstation/text_layout.hpp"

namespace autochroma::groundstation {
namespace {

std::string twoPlaces(float v) {
  return std::isnan(v) ? std::string("n/a") : format("%.2f", static_cast<double>(v));
}

}  // namespace

const char* healthStateLabel(telemetry::MapHealth::State state) {
  switch (state) {
    case telemetry::MapHealth::HEALTHY:
      return "healthy";
    case telemetry::MapHealth::SUSPECT:
      return "suspect";
    case telemetry::MapHealth::FAILED:
      return "FAILED";
    default:
      return "unknown";
  }
}

std::string mapHealthHeading(const telemetry::MapHealth& h) {
  return format("Map health  auto relearn %s  relearnings %u", h.auto_relearn() ? "on" : "OFF",
                h.relearn_count());
}

std::optional<std::string> mapHealthAlarm(const telemetry::MapHealth& h) {
  std::string failed;
  const telemetry::MapHealth::Color* only = nullptr;
  int count = 0;
  for (const telemetry::MapHealth::Color& c : h.colors()) {
    if (c.state() != telemetry::MapHealth::FAILED) continue;
    failed += (count++ > 0 ? ", " : "") + c.name();
    only = &c;
  }
  if (h.global_change()) {
    return "ALARM: light changed everywhere" + (count > 0 ? "; " + failed + " failed" : "");
  }
  if (count == 1) {
    return "ALARM: " + only->name() + " failed (share " + twoPlaces(only->share()) + ", baseline " +
           twoPlaces(only->baseline_share()) + ")";
  }
  if (count > 1) return "ALARM: " + failed + " failed";
  return std::nullopt;
}

std::string mapHealthRow(const telemetry::MapHealth::Color& c) {
  return format("%-10s %-8s share %s / %s  p %s", fitWidth(c.name(), 10).c_str(),
                healthStateLabel(c.state()), twoPlaces(c.share()).c_str(),
                twoPlaces(c.baseline_share()).c_str(), twoPlaces(c.p_value()).c_str());
}

int mapHealthLines(const telemetry::MapHealth& h) {
  return 1 + (mapHealthAlarm(h) ? 1 : 0) + h.colors_size();
}

}  // namespace autochroma::groundstation
