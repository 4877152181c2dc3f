// What the robot knows of each colour while it runs Algorithm 1: whether the
// colour is known (learnt and valid) or still to be attempted (Colors[] not
// yet reached), its model, and its record for the report.
//
// The models are held here, once. The colour map is built from them and
// written by nothing else: publish() is UpdateColorMap (line 17), forget()
// RemoveFromMap (line 19). Between LearnGaussParams/LearnHistVals and the
// next publish() a colour's new model is here and not yet in the map, as in
// the paper, where the map is regenerated only every so often.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "vision/color_map.hpp"
#include "vision/color_model.hpp"
#include "vision/color_space.hpp"
#include "vision/gaussian_model.hpp"
#include "vision/histogram_model.hpp"

namespace autochroma::learning {

// What happened to one colour: what the report and telemetry show of it.
struct ColorRecord {
  double p_value = -1.0;      // of the last Algorithm 2 test; -1: never tested
  size_t samples = 0;         // pixels the last model was learnt from
  int attempts = 0;           // models learnt (a failed Valid() retries)
  int refinements = 0;        // other objects a valid histogram was updated from
  double learnt_at_s = -1.0;  // clock time when it was validated; -1: never

  bool operator==(const ColorRecord&) const = default;
};

// A colour validated in an earlier run (a state directory's, firmware/state/),
// known again from the start of this one: restore() takes it.
struct RestoredColor {
  int color = -1;
  vision::ColorModel model;
  ColorRecord record;
};

// What a known colour keeps if its attempt ends now (ColorLedger::validated()).
struct ValidatedColor {
  const vision::ColorModel& model;
  const ColorRecord& record;
};

class ColorLedger {
 public:
  // `colors` colours, each to be attempted, none known, no model. `map` must
  // have as many colours; the ledger builds it with `params`.
  ColorLedger(size_t colors, vision::ColorMap& map, const vision::ColorMapParams& params);

  size_t size() const { return models_.size(); }
  // By colour, as spans of bool for the planner.
  std::span<const bool> known() const { return {known_.data(), size()}; }
  std::span<const bool> pending() const { return {pending_.data(), size()}; }
  bool isKnown(int color) const { return known_[index(color)]; }
  const ColorRecord& record(int color) const { return records_[index(color)]; }
  const std::vector<vision::ColorModel>& models() const { return models_; }
  // The map built from them, for segmenting and saving.
  const vision::ColorMap& map() const { return map_; }
  const vision::ColorModel& model(int color) const { return models_[index(color)]; }
  // The mean of the samples the colour was first learnt from.
  const vision::Vec3& learntMean(int color) const { return learnt_mean_[index(color)]; }
  // A known colour's model and record as they last passed Valid(): while it is
  // refined, the checkpoint's, not the refinement in progress. This is what
  // the state directory saves. Nothing for a colour not known.
  std::optional<ValidatedColor> validated(int color) const;

  // Lines 11-14: `model`, learnt from `samples` (whose mean is kept), is the
  // colour's; the record counts an attempt with this p-value (-1: no test).
  void learnt(int color, vision::ColorModel model, std::span<const vision::Color3> samples,
              double p_value);
  // Line 15 from another object: the checkpointed histogram (checkpoint())
  // updated with `samples` is the colour's, until validated or rolled back.
  // False, and nothing changed, when the checkpoint holds no histogram.
  bool refined(int color, std::span<const vision::Color3> samples);

  void publish();  // line 17: the map from every model here
  // Line 19: the colour's statistics are deleted and the map drops it.
  void forget(int color);

  // Valid() passed: the colour is known from now (`now_s`) on.
  void validate(int color, double now_s);
  // Line 25, the colour's attempt over: no longer to be attempted, and known
  // only if `valid` with a model (validated at `now_s`). One learnt but not
  // validated is forgotten rather than trusted.
  void close(int color, bool valid, double now_s);
  // Line 25 for a colour validated before it was refined: it stays known,
  // with the last model that passed Valid() (rollback()).
  void closeRefined(int color);
  // An operator's relearn: forgotten, not known, to be attempted again.
  void reopen(int color);
  // A relearning after a change of the whole light (issue 27): to be
  // attempted again, but kept known with its model, and in the map, until a
  // new model is learnt and validated (or fails Valid() and is removed).
  // With every colour forgotten the robot has dead reckoning alone, and
  // relearning from a pose that drifts learnt 3 colours of 9.
  void requeue(int color);
  // A colour validated before this run (`restored.model` learnt): known, not
  // to be attempted, with its model and record. Not in the map until the
  // next publish(), so that restoring several builds the map once.
  void restore(const RestoredColor& restored);

  // Refining keeps the colour's validated model and record (checkpoint());
  // rollback() puts them back, and the map with them, if a refinement
  // replaced them since.
  void checkpoint(int color);
  void rollback(int color);

 private:
  size_t index(int color) const { return static_cast<size_t>(color); }

  vision::ColorMap& map_;
  vision::ColorMapParams params_;
  std::vector<vision::ColorModel> models_;
  // Flags per colour, as arrays because the planner takes spans of bool and
  // std::vector<bool> has no bools to point at.
  std::array<bool, vision::kMaxColors> known_{};
  std::array<bool, vision::kMaxColors> pending_{};
  std::array<ColorRecord, vision::kMaxColors> records_{};
  std::array<vision::Vec3, vision::kMaxColors> learnt_mean_{};

  struct Checkpoint {
    int color = -1;
    vision::ColorModel model;
    ColorRecord record;
    bool replaced = false;  // a refined model has taken its place since
  };
  Checkpoint checkpoint_;
};

}  // namespace autochroma::learning
