#include "app/sim/freespace_shard.hpp"

#include "app/sim/experiment_record.hpp"
#include "freespace/trainer.hpp"

namespace autochroma::app {
namespace {

void writeSetting(RecordWriter& w, freespace::ClassifierKind kind, freespace::FeatureSpace space) {
  w.text("kind", freespace::name(kind)).text("space", freespace::name(space));
}

base::Status readSetting(RecordReader& r, freespace::ClassifierKind* kind,
                         freespace::FeatureSpace* space) {
  std::string text;
  AUTOCHROMA_READ(text("kind"), text);
  const auto k = freespace::parseClassifierKind(text);
  if (!k) return base::Error{"field 'kind': " + k.error()};
  *kind = k.value();
  AUTOCHROMA_READ(text("space"), text);
  const auto s = freespace::parseFeatureSpace(text);
  if (!s) return base::Error{"field 'space': " + s.error()};
  *space = s.value();
  return base::Ok{};
}

void writeChosen(RecordWriter& w, const ChosenSetting& c) {
  writeSetting(w, c.kind, c.space);
  w.integer("n", c.n).number("theta", c.theta).number("cv_f", c.cv_f).number("f", c.f);
}

base::Status readChosen(RecordReader& r, ChosenSetting* c) {
  if (auto s = readSetting(r, &c->kind, &c->space); !s) return s;
  long long n = 0;
  AUTOCHROMA_READ(integer("n"), n);
  c->n = static_cast<int>(n);
  AUTOCHROMA_READ(number("theta"), c->theta);
  AUTOCHROMA_READ(number("cv_f"), c->cv_f);
  AUTOCHROMA_READ(number("f"), c->f);
  return base::Ok{};
}

void writeScore(RecordWriter& w, const TrainedScore& s) {
  w.text("what", s.what)
      .number("f", s.f)
      .number("f_truth", s.f_truth)
      .number("theta", s.theta)
      .integer("n", s.n);
}

base::Status readScore(RecordReader& r, TrainedScore* s) {
  AUTOCHROMA_READ(text("what"), s->what);
  AUTOCHROMA_READ(number("f"), s->f);
  AUTOCHROMA_READ(number("f_truth"), s->f_truth);
  AUTOCHROMA_READ(number("theta"), s->theta);
  long long n = 0;
  AUTOCHROMA_READ(integer("n"), n);
  s->n = static_cast<int>(n);
  return base::Ok{};
}

// A count field, bounded so that a corrupt record cannot ask for much.
base::Expected<size_t> count(RecordReader& r, const char* name, size_t max) {
  const auto n = r.integer(name);
  if (!n) return base::Error{n.error()};
  if (n.value() < 0 || static_cast<unsigned long long>(n.value()) > max)
    return base::Error{"field '" + std::string(name) + "': " + std::to_string(n.value()) +
                       " is not 0.." + std::to_string(max)};
  return static_cast<size_t>(n.value());
}

}  // namespace

std::string freeSpaceRecord(const FreeSpaceTrialResult& t) {
  RecordWriter w;
  w.integer("maze", t.maze)
      .integer("seed", static_cast<long long>(t.seed))
      .flag("ok", t.ok)
      .text("error", t.error)
      .number("wall_s", t.wall_s)
      .number("label_f", t.label_f)
      .integer("grids", static_cast<long long>(t.grids.size()));
  for (const SweepGrid& g : t.grids) {
    writeSetting(w, g.setting.kind, g.setting.space);
    std::vector<double> f;
    for (const std::vector<double>& row : g.f)
      f.insert(f.end(), row.begin(), row.end());
    std::vector<int> parameters;
    for (size_t p : g.parameters)
      parameters.push_back(static_cast<int>(p));
    w.integers("ns", g.ns)
        .numbers("thetas", g.thetas)
        .numbers("f", f)
        .integers("parameters", parameters);
  }
  const AutomaticChoices& c = t.choices;
  w.integer("per_setting", static_cast<long long>(c.per_setting.size()));
  for (const ChosenSetting& s : c.per_setting)
    writeChosen(w, s);
  writeChosen(w, c.overall);
  writeScore(w, c.overall_trained);
  w.number("selection_cpu_s", c.selection_cpu_s).integer("fits", static_cast<long long>(c.fits));
  for (const auto* scores : {&c.before, &c.after}) {
    w.integer(scores == &c.before ? "before" : "after", static_cast<long long>(scores->size()));
    for (const TrainedScore& s : *scores)
      writeScore(w, s);
  }
  return w.line();
}

base::Expected<FreeSpaceTrialResult> parseFreeSpaceRecord(const std::string& fields) {
  RecordReader r(fields);
  FreeSpaceTrialResult t;
  long long maze = 0, seed = 0;
  AUTOCHROMA_READ(integer("maze"), maze);
  AUTOCHROMA_READ(integer("seed"), seed);
  if (maze < 0 || maze > 1 || seed < 0) return base::Error{"fields 'maze', 'seed': out of range"};
  t.maze = static_cast<int>(maze);
  t.seed = static_cast<uint64_t>(seed);
  AUTOCHROMA_READ(flag("ok"), t.ok);
  AUTOCHROMA_READ(text("error"), t.error);
  AUTOCHROMA_READ(number("wall_s"), t.wall_s);
  AUTOCHROMA_READ(number("label_f"), t.label_f);
  size_t n = 0;
  {
    const auto c_ = count(r, "grids", 64);
    if (!c_) return base::Error{c_.error()};
    n = c_.value();
  }
  for (size_t i = 0; i < n; ++i) {
    SweepGrid g;
    if (auto s = readSetting(r, &g.setting.kind, &g.setting.space); !s)
      return base::Error{s.error()};
    std::vector<double> f;
    std::vector<int> parameters;
    AUTOCHROMA_READ(integers("ns"), g.ns);
    AUTOCHROMA_READ(numbers("thetas"), g.thetas);
    AUTOCHROMA_READ(numbers("f"), f);
    AUTOCHROMA_READ(integers("parameters"), parameters);
    if (f.size() != g.ns.size() * g.thetas.size() || parameters.size() != g.ns.size())
      return base::Error{"grid " + std::to_string(i + 1) +
                         ": 'f' must hold ns x thetas values and 'parameters' one per n"};
    for (size_t k = 0; k < g.ns.size(); ++k)
      g.f.emplace_back(f.begin() + static_cast<std::ptrdiff_t>(k * g.thetas.size()),
                       f.begin() + static_cast<std::ptrdiff_t>((k + 1) * g.thetas.size()));
    for (int p : parameters) {
      if (p < 0) return base::Error{"grid " + std::to_string(i + 1) + ": negative parameters"};
      g.parameters.push_back(static_cast<size_t>(p));
    }
    t.grids.push_back(std::move(g));
  }
  AutomaticChoices& c = t.choices;
  {
    const auto c_ = count(r, "per_setting", 64);
    if (!c_) return base::Error{c_.error()};
    n = c_.value();
  }
  c.per_setting.resize(n);
  for (ChosenSetting& s : c.per_setting)
    if (auto st = readChosen(r, &s); !st) return base::Error{st.error()};
  if (auto st = readChosen(r, &c.overall); !st) return base::Error{st.error()};
  if (auto st = readScore(r, &c.overall_trained); !st) return base::Error{st.error()};
  AUTOCHROMA_READ(number("selection_cpu_s"), c.selection_cpu_s);
  long long fits = 0;
  AUTOCHROMA_READ(integer("fits"), fits);
  if (fits < 0) return base::Error{"field 'fits': negative"};
  c.fits = static_cast<size_t>(fits);
  for (auto* scores : {&c.before, &c.after}) {
    {
      const auto c_ = count(r, scores == &c.before ? "before" : "after", 256);
      if (!c_) return base::Error{c_.error()};
      n = c_.value();
    }
    scores->resize(n);
    for (TrainedScore& s : *scores)
      if (auto st = readScore(r, &s); !st) return base::Error{st.error()};
  }
  if (auto s = r.finish(); !s) return base::Error{s.error()};
  return t;
}

std::vector<std::pair<std::string, std::string>> freeSpaceSettings(
    int trials, uint64_t first_seed, const std::vector<std::string>& maze_names,
    const std::vector<std::string>& digests) {
  std::vector<std::pair<std::string, std::string>> s{{"trials", std::to_string(trials)},
                                                     {"first-seed", std::to_string(first_seed)}};
  for (size_t i = 0; i < digests.size() && i < maze_names.size(); ++i)
    s.emplace_back("world:" + maze_names[i], digests[i]);
  return s;
}

base::Expected<int> freeSpaceTrialsFromSettings(const std::vector<ShardSetting>& settings,
                                                uint64_t first_seed,
                                                const std::vector<std::string>& maze_names) {
  const auto at = [&](size_t i) {
    return settings[i].path + ":" + std::to_string(settings[i].line) + ": ";
  };
  if (settings.size() < 2 || settings[0].key != "trials" || settings[1].key != "first-seed")
    return base::Error{(settings.empty() ? std::string() : at(0)) +
                       "settings 'trials' and 'first-seed' expected first"};
  const int trials = std::atoi(settings[0].value.c_str());
  if (trials < 1 || std::to_string(trials) != settings[0].value)
    return base::Error{at(0) + "trials: '" + settings[0].value + "' is not a positive integer"};
  if (settings[1].value != std::to_string(first_seed))
    return base::Error{at(1) + "first-seed: " + settings[1].value + ", this build runs from " +
                       std::to_string(first_seed)};
  for (size_t i = 2; i < settings.size(); ++i) {
    const size_t m = i - 2;
    if (m >= maze_names.size() || settings[i].key != "world:" + maze_names[m])
      return base::Error{at(i) + "setting '" + settings[i].key + "' unexpected"};
  }
  return trials;
}

std::string freeSpaceTimingsCsv(const std::vector<FreeSpaceTrialResult>& trials,
                                const std::vector<std::string>& maze_names) {
  std::string csv = "maze,seed,wall_s,selection_cpu_s\n";
  for (const FreeSpaceTrialResult& t : trials)
    csv += maze_names.at(static_cast<size_t>(t.maze)) + "," + std::to_string(t.seed) + "," +
           exactNumber(t.wall_s) + "," + exactNumber(t.choices.selection_cpu_s) + "\n";
  return csv;
}

}  // namespace autochroma::app
