#include "telemetry/param_table.hpp"

#include <cmath>
#include <cstdio>

namespace autochroma::telemetry {

std::string formatParamValue(ParamType type, double value) {
  char text[40];
  if (type == ParamType::kInt32) {
    std::snprintf(text, sizeof text, "%lld", static_cast<long long>(std::llround(value)));
  } else {
    // 9 significant digits: a float (the wire type) survives the round trip.
    std::snprintf(text, sizeof text, "%.9g", value);
  }
  return text;
}

base::Status ParamTable::add(ParamSpec spec, ParamBinding binding) {
  if (spec.name.empty() || spec.name.size() > kMaxParamNameLen) {
    return base::Error{"parameter '" + spec.name + "': name must be 1-16 characters"};
  }
  if (find(spec.name)) return base::Error{"parameter '" + spec.name + "': defined twice"};
  if (!(spec.min <= spec.max)) return base::Error{"parameter '" + spec.name + "': empty range"};
  if (spec.default_value < spec.min || spec.default_value > spec.max)
    return base::Error{"parameter '" + spec.name + "': default outside its range"};
  if (!binding.get || !binding.set)
    return base::Error{"parameter '" + spec.name + "': not bound to a field"};
  entries_.push_back({std::move(spec), std::move(binding)});
  return base::Ok{};
}

base::Status ParamTable::addStored(ParamSpec spec) {
  stored_.push_back(std::make_unique<double>(spec.default_value));
  return add(std::move(spec), bindField(*stored_.back()));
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

}  // namespace autochroma::telemetry
