#include "world/parse.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include "base/atomic_file.hpp"
#include "world/world_checks.hpp"

namespace autochroma::planning {
namespace {

// Keeps the first error protobuf's parser reports, with 1-based positions.
class FirstError : public google::protobuf::io::ErrorCollector {
 public:
  explicit FirstError(const std::string& source) : source_(source) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!message_.empty()) return;
    message_ = source_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " +
               message;
  }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::string message_;
};

}  // namespace

namespace detail {

std::string parseText(std::string_view text, const std::string& source,
                      google::protobuf::Message* out) {
  FirstError errors(source);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  const std::string owned(text);
  if (parser.ParseFromString(owned, out)) return "";
  if (!errors.message().empty()) return errors.message();
  return source + ": not a " + out->GetDescriptor()->name() + " in text format";
}

}  // namespace detail

base::Expected<world::World> parseWorld(std::string_view text, const std::string& source) {
  world::World w;
  if (std::string error = detail::parseText(text, source, &w); !error.empty()) {
    return base::Error{std::move(error)};
  }
  if (const std::string problem = detail::firstProblem(w); !problem.empty()) {
    return base::Error{source + ": " + problem};
  }
  return w;
}

base::Expected<world::World> loadWorld(const std::string& path) {
  const auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  return parseWorld(text.value(), path);
}

}  // namespace autochroma::planning
