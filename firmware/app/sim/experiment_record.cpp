#include "app/sim/experiment_record.hpp"

#include <algorithm>
#include <charconv>
#include <system_error>

namespace autochroma::app {

std::string exactNumber(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

base::Expected<double> parseExactNumber(std::string_view text) {
  double value = 0.0;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || end != last)
    return base::Error{"'" + std::string(text) + "' is not a number"};
  return value;
}

std::string escapeField(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '\\':
        out += "\\\\";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out;
}

base::Expected<std::string> unescapeField(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\') {
      out += text[i];
      continue;
    }
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    switch (next) {
      case '\\':
        out += '\\';
        break;
      case 't':
        out += '\t';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      default:
        return base::Error{"bad escape at character " + std::to_string(i + 1)};
    }
    ++i;
  }
  return out;
}

void RecordWriter::begin(std::string_view name) {
  if (!line_.empty()) line_ += '\t';
  line_ += name;
  line_ += '=';
}

RecordWriter& RecordWriter::text(std::string_view name, std::string_view value) {
  begin(name);
  line_ += escapeField(value);
  return *this;
}

RecordWriter& RecordWriter::number(std::string_view name, double value) {
  begin(name);
  line_ += exactNumber(value);
  return *this;
}

RecordWriter& RecordWriter::integer(std::string_view name, long long value) {
  begin(name);
  line_ += std::to_string(value);
  return *this;
}

RecordWriter& RecordWriter::flag(std::string_view name, bool value) {
  begin(name);
  line_ += value ? '1' : '0';
  return *this;
}

RecordWriter& RecordWriter::numbers(std::string_view name, const std::vector<double>& values) {
  begin(name);
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line_ += ',';
    line_ += exactNumber(values[i]);
  }
  return *this;
}

RecordWriter& RecordWriter::integers(std::string_view name, const std::vector<int>& values) {
  begin(name);
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line_ += ',';
    line_ += std::to_string(values[i]);
  }
  return *this;
}

base::Expected<std::string_view> RecordReader::raw(std::string_view name) {
  const std::string want(name);
  if (rest_.empty() && started_)
    return base::Error{"field '" + want + "' missing: the record ends before it"};
  started_ = true;
  const size_t tab = rest_.find('\t');
  const std::string_view field = rest_.substr(0, tab);
  rest_ = tab == std::string_view::npos ? std::string_view() : rest_.substr(tab + 1);
  const size_t eq = field.find('=');
  if (eq == std::string_view::npos || field.substr(0, eq) != name)
    return base::Error{"field '" + want + "' expected, found '" +
                       std::string(field.substr(0, std::min<size_t>(field.size(), 40))) + "'"};
  return field.substr(eq + 1);
}

base::Expected<std::string> RecordReader::text(std::string_view name) {
  const auto r = raw(name);
  if (!r) return base::Error{r.error()};
  auto value = unescapeField(r.value());
  if (!value) return base::Error{"field '" + std::string(name) + "': " + value.error()};
  return value;
}

base::Expected<double> RecordReader::number(std::string_view name) {
  const auto r = raw(name);
  if (!r) return base::Error{r.error()};
  const auto value = parseExactNumber(r.value());
  if (!value) return base::Error{"field '" + std::string(name) + "': " + value.error()};
  return value;
}

base::Expected<long long> RecordReader::integer(std::string_view name) {
  const auto r = raw(name);
  if (!r) return base::Error{r.error()};
  long long value = 0;
  const char* last = r.value().data() + r.value().size();
  const auto [end, ec] = std::from_chars(r.value().data(), last, value);
  if (r.value().empty() || ec != std::errc() || end != last)
    return base::Error{"field '" + std::string(name) + "': '" + std::string(r.value()) +
                       "' is not an integer"};
  return value;
}

base::Expected<bool> RecordReader::flag(std::string_view name) {
  const auto r = raw(name);
  if (!r) return base::Error{r.error()};
  if (r.value() != "0" && r.value() != "1")
    return base::Error{"field '" + std::string(name) + "': '" + std::string(r.value()) +
                       "' is not 0 or 1"};
  return r.value() == "1";
}

base::Expected<std::vector<double>> RecordReader::numbers(std::string_view name) {
  const auto r = raw(name);
  if (!r) return base::Error{r.error()};
  std::vector<double> values;
  std::string_view rest = r.value();
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    const auto v = parseExactNumber(rest.substr(0, comma));
    if (!v)
      return base::Error{"field '" + std::string(name) + "', item " +
                         std::to_string(values.size() + 1) + ": " + v.error()};
    values.push_back(v.value());
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
    if (rest.empty()) return base::Error{"field '" + std::string(name) + "': a comma at the end"};
  }
  return values;
}

base::Expected<std::vector<int>> RecordReader::integers(std::string_view name) {
  const auto r = raw(name);
  if (!r) return base::Error{r.error()};
  std::vector<int> values;
  std::string_view rest = r.value();
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    int value = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size())
      return base::Error{"field '" + std::string(name) + "', item " +
                         std::to_string(values.size() + 1) + ": '" + std::string(item) +
                         "' is not an integer"};
    values.push_back(value);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
    if (rest.empty()) return base::Error{"field '" + std::string(name) + "': a comma at the end"};
  }
  return values;
}

base::Status RecordReader::finish() const {
  if (!rest_.empty()) {
    const std::string_view next = rest_.substr(0, rest_.find('\t'));
    return base::Error{"unexpected field '" +
                       std::string(next.substr(0, std::min<size_t>(next.size(), 40))) +
                       "' after the last"};
  }
  return base::Ok{};
}

std::string joinCommas(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items)
    s += (s.empty() ? "" : ",") + i;
  return s;
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> items;
  size_t at = 0;
  while (!text.empty() && at <= text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    items.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  return items;
}

}  // namespace autochroma::app
