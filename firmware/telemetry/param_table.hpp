// One table of every tunable (parameters live in one table, each with
// a name, unit, range and default), bound to the fields the code really reads,
// so a set is seen by the next reader of that field without a second copy.
//
// The specs are the wire's (proto/wire/param_spec.hpp): the ground station
// knows the same names, units and ranges. This side adds the bindings. Values
// travel as doubles inside the table; kInt32 parameters hold whole numbers
// only. Every set is range-checked and refused with an error that names the
// parameter, the value and the range; a refused set leaves the field as it was.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/expected.hpp"
#include "wire/param_spec.hpp"

namespace autochroma::telemetry {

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

// A binding for the spec of this name.
struct NamedBinding {
  std::string name;
  ParamBinding binding;
};

class ParamTable {
 public:
  // Fails for a name that is empty or too long, a duplicate, an empty range or
  // a default outside it.
  base::Status add(wire::ParamSpec spec, ParamBinding binding);

  size_t size() const { return entries_.size(); }
  const wire::ParamSpec& spec(size_t index) const { return entries_[index].spec; }
  std::optional<size_t> find(std::string_view name) const;
  double value(size_t index) const { return entries_[index].binding.get(); }

  // Whether `value` is acceptable for the parameter, without setting it.
  base::Status check(size_t index, double value) const;
  base::Status set(size_t index, double value);
  base::Status set(std::string_view name, double value);
  void resetToDefaults();

 private:
  struct Entry {
    wire::ParamSpec spec;
    ParamBinding binding;
  };
  std::vector<Entry> entries_;
};

// Every spec bound by name, in the specs' order. Fails naming the first spec
// without a binding, binding without a spec, or spec add() refuses.
base::Expected<ParamTable> bindParamTable(std::span<const wire::ParamSpec> specs,
                                          std::vector<NamedBinding> bindings);

}  // namespace autochroma::telemetry
