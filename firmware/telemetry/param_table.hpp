// One table of every tunable (STYLE.md: parameters live in one table, each with
// a name, unit, range and default), bound to the fields the code really reads,
// so a set is seen by the next reader of that field without a second copy.
//
// Names are MAVLink param_ids: at most 16 characters. Values travel as doubles
// inside the table; kInt32 parameters hold whole numbers only. Every set is
// range-checked and refused with an error that names the parameter, the value
// and the range; a refused set leaves the field as it was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::telemetry {

inline constexpr size_t kMaxParamNameLen = 16;  // MAVLink param_id

enum class ParamType : uint8_t { kReal32, kInt32 };

struct ParamSpec {
  std::string name;
  std::string unit;
  ParamType type = ParamType::kReal32;
  double min = 0.0;
  double max = 0.0;
  double default_value = 0.0;
  std::string description;
};

// How a parameter reaches the field it stands for.
struct ParamBinding {
  std::function<double()> get;
  std::function<void(double)> set;
};

// Binds a field of any arithmetic type.
template <typename T>
ParamBinding bindField(T& field) {
  return {[&field] { return static_cast<double>(field); },
          [&field](double v) { field = static_cast<T>(v); }};
}

class ParamTable {
 public:
  // Fails for a name that is empty or too long, a duplicate, an empty range or
  // a default outside it.
  base::Status add(ParamSpec spec, ParamBinding binding);
  // A value the table keeps itself: for modules not written yet (the
  // free-space classifiers), so their parameters already have a name, a range
  // and persistence. It starts at the default.
  base::Status addStored(ParamSpec spec);

  size_t size() const { return entries_.size(); }
  const ParamSpec& spec(size_t index) const { return entries_[index].spec; }
  std::optional<size_t> find(std::string_view name) const;
  double value(size_t index) const { return entries_[index].binding.get(); }

  // Whether `value` is acceptable for the parameter, without setting it.
  base::Status check(size_t index, double value) const;
  base::Status set(size_t index, double value);
  base::Status set(std::string_view name, double value);
  void resetToDefaults();

 private:
  struct Entry {
    ParamSpec spec;
    ParamBinding binding;
  };
  std::vector<Entry> entries_;
  // Storage for addStored() values; stable addresses (bindings point into it).
  std::vector<std::unique_ptr<double>> stored_;
};

// "1.5" or "12": how the file and the messages print a value of this type.
std::string formatParamValue(ParamType type, double value);

}  // namespace autochroma::telemetry
