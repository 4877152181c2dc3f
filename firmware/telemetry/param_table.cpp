#include "telemetry/param_table.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::telemetry {

using wire::formatParamValue;
using wire::ParamSpec;
using wire::ParamType;

base::Status ParamTable::add(ParamSpec spec, ParamBinding binding) {
  if (auto valid = wire::validateParamSpec(spec); !valid) return valid;
  if (find(spec.name)) return base::Error{"parameter '" + spec.name + "': defined twice"};
  if (!binding.get || !binding.set)
    return base::Error{"parameter '" + spec.name + "': not bound to a field"};
  entries_.push_back({std::move(spec), std::move(binding)});
  return base::Ok{};
}

std::optional<size_t> ParamTable::find(std::string_view name) const {
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].spec.name == name) return i;
  }
  return std::nullopt;
}

base::Status ParamTable::check(size_t index, double value) const {
  const ParamSpec& s = entries_[index].spec;
  if (!std::isfinite(value))
    return base::Error{s.name + ": " + formatParamValue(ParamType::kReal32, value) +
                       " is not a finite number"};
  if (s.type == ParamType::kInt32 && value != std::trunc(value)) {
    return base::Error{s.name + ": " + formatParamValue(ParamType::kReal32, value) +
                       " is not a whole number"};
  }
  if (value < s.min || value > s.max) {
    return base::Error{s.name + ": " + formatParamValue(s.type, value) + " outside [" +
                       formatParamValue(s.type, s.min) + ", " + formatParamValue(s.type, s.max) +
                       "]" + (s.unit.empty() ? "" : " " + s.unit)};
  }
  return base::Ok{};
}

base::Status ParamTable::set(size_t index, double value) {
  if (auto ok = check(index, value); !ok) return ok;
  entries_[index].binding.set(value);
  return base::Ok{};
}

base::Status ParamTable::set(std::string_view name, double value) {
  const auto index = find(name);
  if (!index) return base::Error{"unknown parameter '" + std::string(name) + "'"};
  return set(*index, value);
}

void ParamTable::resetToDefaults() {
  for (Entry& e : entries_)
    e.binding.set(e.spec.default_value);
}

base::Expected<ParamTable> bindParamTable(std::span<const ParamSpec> specs,
                                          std::vector<NamedBinding> bindings) {
  ParamTable table;
  for (const ParamSpec& spec : specs) {
    auto bound = std::find_if(bindings.begin(), bindings.end(),
                              [&](const NamedBinding& b) { return b.name == spec.name; });
    if (bound == bindings.end())
      return base::Error{"parameter '" + spec.name + "': not bound to a field"};
    if (auto ok = table.add(spec, std::move(bound->binding)); !ok) return base::Error{ok.error()};
    bindings.erase(bound);
  }
  if (!bindings.empty()) {
    const std::string& name = bindings.front().name;
    return base::Error{"binding '" + name +
                       "': " + (table.find(name) ? "bound twice" : "no parameter of that name")};
  }
  return table;
}

}  // namespace autochroma::telemetry
