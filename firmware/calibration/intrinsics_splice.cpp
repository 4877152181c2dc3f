#include "calibration/intrinsics_splice.hpp"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>

#include "base/atomic_file.hpp"
#include "robot/robot_file.hpp"

namespace autochroma::calibration {
namespace {

// A field whose value is a message: `name {`, `name: {`, `name <`; `open`
// is the bracket's offset, `close` its partner's.
struct Block {
  size_t name = 0;
  size_t open = 0;
  size_t close = 0;
};

// Walks protobuf text format just enough to find message fields by name at
// one depth: comments (# to the end of the line) and quoted strings (with
// backslash escapes) are skipped, so braces inside them do not count.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  // The field `name` directly inside [from, to) (depth 0 there).
  std::optional<Block> find(std::string_view name, size_t from, size_t to) const {
    int depth = 0;
    for (size_t i = from; i < to;) {
      const char c = text_[i];
      if (c == '#') {
        i = lineEnd(i);
      } else if (c == '"' || c == '\'') {
        i = stringEnd(i);
      } else if (c == '{' || c == '<') {
        ++depth;
        ++i;
      } else if (c == '}' || c == '>') {
        --depth;
        ++i;
      } else if (isIdentStart(c) && (i == 0 || !isIdent(text_[i - 1]))) {
        size_t end = i;
        while (end < to && isIdent(text_[end]))
          ++end;
        if (depth == 0 && text_.substr(i, end - i) == name) {
          const size_t open = skipToOpener(end, to);
          if (open < to) {
            const size_t close = matching(open, to);
            if (close < to) return Block{i, open, close};
            return std::nullopt;
          }
        }
        i = end;
      } else {
        ++i;
      }
    }
    return std::nullopt;
  }

  // The whitespace that starts the line holding `at`.
  std::string indentOf(size_t at) const {
    size_t start = at;
    while (start > 0 && text_[start - 1] != '\n')
      --start;
    size_t end = start;
    while (end < at && (text_[end] == ' ' || text_[end] == '\t'))
      ++end;
    return std::string(text_.substr(start, end - start));
  }
  // Whether only spaces lie between the line's start and `at`.
  bool startsLine(size_t at) const {
    for (size_t i = at; i > 0; --i) {
      const char c = text_[i - 1];
      if (c == '\n') return true;
      if (c != ' ' && c != '\t') return false;
    }
    return true;
  }
  size_t lineStart(size_t at) const {
    while (at > 0 && text_[at - 1] != '\n')
      --at;
    return at;
  }

 private:
  static bool isIdentStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
  }
  static bool isIdent(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  }
  size_t lineEnd(size_t i) const {
    while (i < text_.size() && text_[i] != '\n')
      ++i;
    return i;
  }
  size_t stringEnd(size_t i) const {
    const char quote = text_[i++];
    while (i < text_.size() && text_[i] != quote && text_[i] != '\n')
      i += text_[i] == '\\' ? 2 : 1;
    return std::min(i + 1, text_.size());
  }
  // After a field name: spaces, comments, an optional ':', then '{' or '<'.
  size_t skipToOpener(size_t i, size_t to) const {
    bool colon = false;
    while (i < to) {
      const char c = text_[i];
      if (c == '#') {
        i = lineEnd(i);
      } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        ++i;
      } else if (c == ':' && !colon) {
        colon = true;
        ++i;
      } else {
        return c == '{' || c == '<' ? i : to;
      }
    }
    return to;
  }
  size_t matching(size_t open, size_t to) const {
    int depth = 0;
    for (size_t i = open; i < to;) {
      const char c = text_[i];
      if (c == '#') {
        i = lineEnd(i);
        continue;
      }
      if (c == '"' || c == '\'') {
        i = stringEnd(i);
        continue;
      }
      if (c == '{' || c == '<') ++depth;
      if ((c == '}' || c == '>') && --depth == 0) return i;
      ++i;
    }
    return to;
  }

  std::string_view text_;
};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

std::string indented(const std::string& fields, const std::string& indent) {
  std::string out;
  size_t start = 0;
  while (start < fields.size()) {
    size_t end = fields.find('\n', start);
    if (end == std::string::npos) end = fields.size();
    out += indent + fields.substr(start, end - start) + "\n";
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string intrinsicsFields(const CameraCalibration& c, const std::string& note) {
  return "fx_px: " + number(c.fx) + "\nfy_px: " + number(c.fy) + "\ncx_px: " + number(c.cx) +
         "\ncy_px: " + number(c.cy) + "\nk1: " + number(c.k1) + "\nk2: " + number(c.k2) +
         "\np1: " + number(c.p1) + "\np2: " + number(c.p2) + "\nk3: " + number(c.k3) +
         "\nwidth_px: " + std::to_string(c.width_px) +
         "\nheight_px: " + std::to_string(c.height_px) +
         "\nrms_reprojection_px: " + number(c.rms_px) + "\nnote: " + quoted(note);
}

base::Expected<std::string> spliceIntrinsics(std::string_view text, const std::string& source,
                                             const std::string& fields) {
  const Scanner scan(text);
  const auto camera = scan.find("camera", 0, text.size());
  if (!camera)
    return base::Error{source + ": no top-level camera { ... } block to write the intrinsics into"};
  const std::string camera_indent = scan.indentOf(camera->name);
  const auto old = scan.find("intrinsics", camera->open + 1, camera->close);
  std::string out(text);
  if (old) {
    // Replace from the field name to its closing bracket; what surrounds
    // it, the comment above included, stays.
    const std::string indent = scan.indentOf(old->name);
    const std::string block = "intrinsics {\n" + indented(fields, indent + "  ") + indent + "}";
    out.replace(old->name, old->close + 1 - old->name, block);
    return out;
  }
  const std::string inner = camera_indent + "  ";
  const std::string block = inner + "intrinsics {\n" + indented(fields, inner + "  ") + inner + "}";
  if (scan.startsLine(camera->close)) {
    out.insert(scan.lineStart(camera->close), block + "\n");
  } else {
    // `camera { v4l2 { ... } }` on one line: the closing brace moves down.
    out.insert(camera->close, "\n" + block + "\n" + camera_indent);
  }
  return out;
}

base::Status writeIntrinsicsInto(const std::string& robot_path, const CameraCalibration& c,
                                 const std::string& note) {
  const auto text = base::readFile(robot_path);
  if (!text) return base::Error{"--robot: " + text.error()};
  const auto spliced = spliceIntrinsics(text.value(), robot_path, intrinsicsFields(c, note));
  if (!spliced) return base::Error{spliced.error()};
  const auto parsed = robot_file::parseRobot(spliced.value(), robot_path);
  if (!parsed) return base::Error{"not written: with the new intrinsics, " + parsed.error()};
  if (parsed.value().camera().backend_case() == robot::Camera::kSim) {
    return base::Error{robot_path +
                       ": camera.sim: a simulated camera takes its lens from the world file; "
                       "not written"};
  }
  const std::string& bytes = spliced.value();
  return base::writeFileAtomically(
      robot_path, std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
}

}  // namespace autochroma::calibration
