#include <charconv>
#include <string>

#include "log/log_records.hpp"

namespace autochroma::hal_log {
namespace {

// The shortest text that reads back as the same double: exact, and short.
std::string number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::string frameText(const std::optional<hal::Frame>& f) {
  if (!f) return "no frame";
  return "frame " + std::to_string(f->sequence) + " " + std::to_string(f->width_px) + "x" +
         std::to_string(f->height_px) + " at " + std::to_string(f->timestamp_us) + " us";
}

template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

std::string describe(const Record& record) {
  const std::string name = typeName(typeOf(record));
  const std::string what = std::visit(
      Overloaded{[](const CameraIntrinsicsRead& c) {
                   return std::to_string(c.value.width_px) + "x" +
                          std::to_string(c.value.height_px);
                 },
                 [](const CameraPoseRead& c) {
                   return "height " + number(c.value.height_m) + ", pan " +
                          number(c.value.pan_rad) + ", tilt " + number(c.value.tilt_rad);
                 },
                 [](const CameraGrab& g) {
                   return "status " + std::to_string(static_cast<int>(g.status)) + ", " +
                          frameText(g.frame);
                 },
                 [](const HeadRead& h) {
                   return "pan " + number(h.value.pan_rad) + ", tilt " + number(h.value.tilt_rad);
                 },
                 [](const SetHead& h) {
                   return "pan " + number(h.value.pan_rad) + ", tilt " + number(h.value.tilt_rad);
                 },
                 [](const JointStatusRead& j) { return std::to_string(static_cast<int>(j.value)); },
                 [](const OdometryRead& o) {
                   return "dx " + number(o.value.dx_m) + ", dy " + number(o.value.dy_m) +
                          ", dtheta " + number(o.value.dtheta_rad);
                 },
                 [](const Walk& c) {
                   return "vx " + number(c.value.vx_mps) + ", vy " + number(c.value.vy_mps) +
                          ", omega " + number(c.value.omega_radps);
                 },
                 [](const RangeRead& s) {
                   return std::string(s.ready ? "ready, " : "not ready, ") +
                          std::to_string(s.scan.ranges_m.size()) + " beams";
                 },
                 [](const OmniGrab& g) { return frameText(g.frame); },
                 [](const EndCycle& e) { return "period " + number(e.period_s) + " s"; },
                 [](const Command& c) {
                   return "kind " + std::to_string(static_cast<int>(c.kind)) + ", argument " +
                          std::to_string(c.argument);
                 },
                 [](const CommandResult& c) { return std::to_string(c.result); },
                 [](const auto&) { return std::string(); }},
      record.body);
  return what.empty() ? name : name + "(" + what + ")";
}

}  // namespace autochroma::hal_log
