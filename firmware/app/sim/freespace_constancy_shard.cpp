#include "app/sim/freespace_constancy_shard.hpp"

#include <cstdio>
#include <span>

#include "app/sim/experiment_record.hpp"
#include "base/atomic_file.hpp"
#include "base/crc32.hpp"

namespace autochroma::app {
namespace {

std::vector<double> flat(const std::vector<std::vector<double>>& grid) {
  std::vector<double> out;
  for (const std::vector<double>& row : grid)
    out.insert(out.end(), row.begin(), row.end());
  return out;
}

base::Expected<std::vector<std::vector<double>>> unflat(const std::vector<double>& values,
                                                        size_t rows, size_t cols,
                                                        const char* name) {
  if (values.size() != rows * cols)
    return base::Error{std::string("field '") + name + "': " + std::to_string(values.size()) +
                       " values, not ns x thetas = " + std::to_string(rows * cols)};
  std::vector<std::vector<double>> grid;
  for (size_t i = 0; i < rows; ++i)
    grid.emplace_back(values.begin() + static_cast<std::ptrdiff_t>(i * cols),
                      values.begin() + static_cast<std::ptrdiff_t>((i + 1) * cols));
  return grid;
}

void writeWorld(RecordWriter& w, const WorldResult& world) {
  w.flag("world_ok", world.ok)
      .text("world_error", world.error)
      .number("label_f", world.label_f)
      .integer("settings", static_cast<long long>(world.settings.size()));
  for (const SettingResult& s : world.settings)
    w.flag("ok", s.ok)
        .text("error", s.error)
        .number("auto_f_laser", s.auto_f_laser)
        .number("auto_f_truth", s.auto_f_truth)
        .number("auto_theta", s.auto_theta)
        .integers("ns", s.ns)
        .numbers("thetas", s.thetas)
        .numbers("f_laser", flat(s.f_laser))
        .numbers("f_truth", flat(s.f_truth));
}

base::Status readWorld(RecordReader& r, WorldResult* world) {
  AUTOCHROMA_READ(flag("world_ok"), world->ok);
  AUTOCHROMA_READ(text("world_error"), world->error);
  AUTOCHROMA_READ(number("label_f"), world->label_f);
  long long n = 0;
  AUTOCHROMA_READ(integer("settings"), n);
  if (n < 0 || n > 256) return base::Error{"field 'settings': out of range"};
  for (long long i = 0; i < n; ++i) {
    SettingResult s;
    std::vector<double> f_laser, f_truth;
    AUTOCHROMA_READ(flag("ok"), s.ok);
    AUTOCHROMA_READ(text("error"), s.error);
    AUTOCHROMA_READ(number("auto_f_laser"), s.auto_f_laser);
    AUTOCHROMA_READ(number("auto_f_truth"), s.auto_f_truth);
    AUTOCHROMA_READ(number("auto_theta"), s.auto_theta);
    AUTOCHROMA_READ(integers("ns"), s.ns);
    AUTOCHROMA_READ(numbers("thetas"), s.thetas);
    AUTOCHROMA_READ(numbers("f_laser"), f_laser);
    AUTOCHROMA_READ(numbers("f_truth"), f_truth);
    auto laser = unflat(f_laser, s.ns.size(), s.thetas.size(), "f_laser");
    if (!laser) return base::Error{laser.error()};
    auto truth = unflat(f_truth, s.ns.size(), s.thetas.size(), "f_truth");
    if (!truth) return base::Error{truth.error()};
    s.f_laser = std::move(laser).value();
    s.f_truth = std::move(truth).value();
    world->settings.push_back(std::move(s));
  }
  return base::Ok{};
}

}  // namespace

std::string constancyRecord(const ConstancyTrial& t, const std::string& picture) {
  RecordWriter w;
  w.integer("seed", static_cast<long long>(t.seed));
  writeWorld(w, t.changed);
  writeWorld(w, t.control);
  w.integer("train_same", t.train_same)
      .integer("train_total", t.train_total)
      .integer("test_changed", t.test_changed)
      .integer("test_total", t.test_total)
      .text("picture", picture);
  return w.line();
}

base::Expected<ConstancyRecord> parseConstancyRecord(const std::string& fields) {
  RecordReader r(fields);
  ConstancyRecord out;
  ConstancyTrial& t = out.trial;
  long long seed = 0;
  AUTOCHROMA_READ(integer("seed"), seed);
  if (seed < 0) return base::Error{"field 'seed': negative"};
  t.seed = static_cast<uint64_t>(seed);
  if (auto s = readWorld(r, &t.changed); !s) return base::Error{s.error()};
  if (auto s = readWorld(r, &t.control); !s) return base::Error{s.error()};
  for (auto [name, to] :
       {std::pair{"train_same", &t.train_same}, std::pair{"train_total", &t.train_total},
        std::pair{"test_changed", &t.test_changed}, std::pair{"test_total", &t.test_total}}) {
    long long v = 0;
    AUTOCHROMA_READ(integer(name), v);
    if (v < 0 || v > 1000000) return base::Error{std::string("field '") + name + "': out of range"};
    *to = static_cast<int>(v);
  }
  AUTOCHROMA_READ(text("picture"), out.picture);
  if (auto s = r.finish(); !s) return base::Error{s.error()};
  return out;
}

std::string sideFileDescription(const std::string& name, const std::string& bytes) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x",
                static_cast<unsigned>(base::crc32(std::span<const uint8_t>(
                    reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()))));
  return name + " " + std::to_string(bytes.size()) + " crc32 " + hex;
}

base::Expected<std::string> readSideFile(const std::string& dir, const std::string& description) {
  const size_t space = description.find(' ');
  const std::string name = description.substr(0, space);
  if (name.empty() || name.find('/') != std::string::npos || space == std::string::npos)
    return base::Error{"picture '" + description + "' is not 'NAME SIZE crc32 XXXXXXXX'"};
  const std::string path = dir + "/" + name;
  auto bytes = base::readFile(path);
  if (!bytes) return base::Error{"picture " + path + ": " + bytes.error()};
  const std::string found = sideFileDescription(name, bytes.value());
  if (found != description)
    return base::Error{"picture " + path + " is '" + found + "', the record says '" + description +
                       "': not the file this shard wrote"};
  return std::move(bytes).value();
}

}  // namespace autochroma::app
