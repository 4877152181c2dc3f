// One line of an experiment's shard file (experiment_shard.hpp): a trial's
// results as tab-separated `name=value` fields in a fixed order. Numbers are
// written with std::to_chars, the shortest text that reads back to the same
// double, so a table built from records read back is byte for byte the table
// built from the results in memory. Text is escaped (\\, \t, \n, \r) so that
// one record is always one line.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::app {

class RecordWriter {
 public:
  RecordWriter& text(std::string_view name, std::string_view value);
  RecordWriter& number(std::string_view name, double value);
  RecordWriter& integer(std::string_view name, long long value);
  RecordWriter& flag(std::string_view name, bool value);
  // Comma-separated; none is an empty value.
  RecordWriter& numbers(std::string_view name, const std::vector<double>& values);
  RecordWriter& integers(std::string_view name, const std::vector<int>& values);
  const std::string& line() const { return line_; }

 private:
  void begin(std::string_view name);
  std::string line_;
};

// Reads the fields back in the order they were written: each call takes the
// next field, which must have that name. Errors name the field.
class RecordReader {
 public:
  explicit RecordReader(std::string_view line) : rest_(line) {}
  base::Expected<std::string> text(std::string_view name);
  base::Expected<double> number(std::string_view name);
  base::Expected<long long> integer(std::string_view name);
  base::Expected<bool> flag(std::string_view name);
  base::Expected<std::vector<double>> numbers(std::string_view name);
  base::Expected<std::vector<int>> integers(std::string_view name);
  // An error if any field is left.
  base::Status finish() const;

 private:
  base::Expected<std::string_view> raw(std::string_view name);
  std::string_view rest_;
  bool started_ = false;
};

// Reads the next field with `r.call` (a RecordReader named r in scope) into
// `to`, or returns its error from the enclosing function, which returns a
// base::Status or base::Expected.
#define AUTOCHROMA_READ(call, to)            \
  do {                                       \
    auto v_ = r.call;                        \
    if (!v_) return base::Error{v_.error()}; \
    to = std::move(v_).value();              \
  } while (false)

// A setting's list of names, "a,b,c", and back ("" is the empty list).
std::string joinCommas(const std::vector<std::string>& items);
std::vector<std::string> splitCommas(const std::string& text);

// Shortest round-trip text of a double, and its reading (the whole text).
std::string exactNumber(double value);
base::Expected<double> parseExactNumber(std::string_view text);

// `text` with \\, tab, newline and CR escaped, and back.
std::string escapeField(std::string_view text);
base::Expected<std::string> unescapeField(std::string_view text);

}  // namespace autochroma::app
