// JsonWriter: exact output for nesting, separators, escaping and numbers, and
// every output checked by a small validating JSON parser (RFC 8259 grammar).
#include "app/json_writer.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace autochroma::app {
namespace {

// A recursive-descent recogniser for RFC 8259 JSON text. Accepts exactly one
// value surrounded by optional whitespace; strings must not hold raw control
// characters; numbers follow the JSON number grammar.
class JsonChecker {
 public:
  explicit JsonChecker(std::string_view text) : s_(text) {}

  bool valid() {
    skipSpace();
    if (!value(0)) return false;
    skipSpace();
    return pos_ == s_.size();
  }

 private:
  static constexpr int kMaxDepth = 64;

  bool atEnd() const { return pos_ >= s_.size(); }
  char peek() const { return atEnd() ? '\0' : s_[pos_]; }
  bool eat(char c) {
    if (peek() != c || atEnd()) return false;
    ++pos_;
    return true;
  }
  bool literal(std::string_view word) {
    if (s_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }
  void skipSpace() {
    while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r'))
      ++pos_;
  }
  static bool isDigit(char c) { return c >= '0' && c <= '9'; }
  static bool isHex(char c) {
    return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
  }

  bool value(int depth) {
    if (depth > kMaxDepth) return false;
    switch (peek()) {
      case '{':
        return object(depth);
      case '[':
        return array(depth);
      case '"':
        return string();
      case 't':
        return literal("true");
      case 'f':
        return literal("false");
      case 'n':
        return literal("null");
      default:
        return number();
    }
  }

  bool object(int depth) {
    eat('{');
    skipSpace();
    if (eat('}')) return true;
    while (true) {
      skipSpace();
      if (!string()) return false;
      skipSpace();
      if (!eat(':')) return false;
      skipSpace();
      if (!value(depth + 1)) return false;
      skipSpace();
      if (eat('}')) return true;
      if (!eat(',')) return false;
    }
  }

  bool array(int depth) {
    eat('[');
    skipSpace();
    if (eat(']')) return true;
    while (true) {
      skipSpace();
      if (!value(depth + 1)) return false;
      skipSpace();
      if (eat(']')) return true;
      if (!eat(',')) return false;
    }
  }

  bool string() {
    if (!eat('"')) return false;
    while (!atEnd()) {
      const auto c = static_cast<unsigned char>(s_[pos_++]);
      if (c == '"') return true;
      if (c < 0x20) return false;
      if (c != '\\') continue;
      if (atEnd()) return false;
      const char e = s_[pos_++];
      if (e == 'u') {
        for (int k = 0; k < 4; ++k) {
          if (atEnd() || !isHex(s_[pos_])) return false;
          ++pos_;
        }
      } else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
        return false;
      }
    }
    return false;  // unterminated
  }

  bool digits() {
    if (!isDigit(peek())) return false;
    while (isDigit(peek()))
      ++pos_;
    return true;
  }

  bool number() {
    eat('-');
    if (eat('0')) {
      if (isDigit(peek())) return false;  // no leading zeros
    } else if (!digits()) {
      return false;
    }
    if (eat('.') && !digits()) return false;
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (!eat('+')) eat('-');
      if (!digits()) return false;
    }
    return true;
  }

  std::string_view s_;
  size_t pos_ = 0;
};

bool isValidJson(std::string_view text) {
  return JsonChecker(text).valid();
}

// The output of one value at the top level, for checking numbers and strings.
template <typename T>
std::string scalar(const T& v) {
  JsonWriter w;
  w.value(v);
  return w.str();
}

TEST(JsonChecker, AcceptsValidAndRejectsInvalidText) {
  // The checker must be able to fail, or the validity checks below prove nothing.
  EXPECT_TRUE(isValidJson(R"({"a":[1,-2.5e+3,true,false,null,"x\u0001\n"],"b":{}})"));
  EXPECT_TRUE(isValidJson("[]"));
  EXPECT_TRUE(isValidJson("0"));
  EXPECT_FALSE(isValidJson(""));
  EXPECT_FALSE(isValidJson(R"({"a":1,})"));
  EXPECT_FALSE(isValidJson(R"([1,,2])"));
  EXPECT_FALSE(isValidJson(R"({"a" 1})"));
  EXPECT_FALSE(isValidJson(R"({"a":1}{"b":2})"));
  EXPECT_FALSE(isValidJson(R"(["a"b"])"));
  EXPECT_FALSE(isValidJson("[\"a\nb\"]"));  // raw control character
  EXPECT_FALSE(isValidJson(R"(["\x"])"));
  EXPECT_FALSE(isValidJson(R"(["\u12"])"));
  EXPECT_FALSE(isValidJson("[nan]"));
  EXPECT_FALSE(isValidJson("[inf]"));
  EXPECT_FALSE(isValidJson("[01]"));
  EXPECT_FALSE(isValidJson("[1.]"));
  EXPECT_FALSE(isValidJson("[1e]"));
  EXPECT_FALSE(isValidJson("[1,2"));
  EXPECT_FALSE(isValidJson("{\"a\":1"));
}

TEST(JsonWriter, EmptyContainers) {
  EXPECT_EQ(JsonWriter().beginObject().endObject().str(), "{}");
  EXPECT_EQ(JsonWriter().beginArray().endArray().str(), "[]");
}

TEST(JsonWriter, FieldsAreKeyValuePairsSeparatedByCommas) {
  JsonWriter w;
  w.beginObject()
      .field("name", "green")
      .field("count", 3)
      .field("valid", true)
      .field("broken", false)
      .field("ratio", 0.5)
      .field("label", std::string("pink"))
      .endObject();
  EXPECT_EQ(w.str(), R"({"name":"green","count":3,"valid":true,"broken":false,"ratio":0.5,)"
                     R"("label":"pink"})");
  EXPECT_TRUE(isValidJson(w.str()));
}

TEST(JsonWriter, KeyThenValueIsTheSameAsField) {
  JsonWriter a;
  a.beginObject().key("x").value(1).key("y").value("z").endObject();
  JsonWriter b;
  b.beginObject().field("x", 1).field("y", "z").endObject();
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(a.str(), R"({"x":1,"y":"z"})");
}

TEST(JsonWriter, ArrayOfScalarsHasCommasBetweenOnly) {
  JsonWriter w;
  w.beginArray().value(1).value(2).value("three").value(false).endArray();
  EXPECT_EQ(w.str(), R"([1,2,"three",false])");
  EXPECT_TRUE(isValidJson(w.str()));
}

TEST(JsonWriter, NestedContainers) {
  JsonWriter w;
  w.beginObject();
  w.key("images").beginArray();
  w.beginObject().field("image", "a.png").key("colors").beginArray().endArray().endObject();
  w.beginObject().field("image", "b.png");
  w.key("colors").beginArray();
  w.beginObject().field("name", "red").field("regions", size_t{2}).endObject();
  w.beginArray().beginArray().endArray().value(1).endArray();
  w.endArray().endObject();
  w.endArray();
  w.key("empty").beginObject().endObject();
  w.field("failures", 0);
  w.endObject();
  EXPECT_EQ(w.str(), R"({"images":[{"image":"a.png","colors":[]},{"image":"b.png","colors":)"
                     R"([{"name":"red","regions":2},[[],1]]}],"empty":{},"failures":0})");
  EXPECT_TRUE(isValidJson(w.str()));
}

TEST(JsonWriter, ContainerAfterContainerGetsAComma) {
  JsonWriter w;
  w.beginArray().beginObject().endObject().beginObject().endObject().beginArray().endArray();
  w.endArray();
  EXPECT_EQ(w.str(), "[{},{},[]]");
}

TEST(JsonWriter, EscapesQuotesAndBackslashes) {
  EXPECT_EQ(scalar("say \"hi\""), R"("say \"hi\"")");
  EXPECT_EQ(scalar("C:\\maps\\a.bin"), R"("C:\\maps\\a.bin")");
  EXPECT_EQ(scalar("\\\""), R"("\\\"")");
  EXPECT_TRUE(isValidJson(scalar("\\\"")));
}

TEST(JsonWriter, EscapesEveryControlCharacter) {
  EXPECT_EQ(scalar("a\nb\tc\rd"), R"("a\u000ab\u0009c\u000dd")");
  EXPECT_EQ(scalar(std::string_view("x\0y", 3)), R"("x\u0000y")");
  EXPECT_EQ(scalar("\x1f"), R"("\u001f")");
  for (int c = 0; c < 0x20; ++c) {
    const std::string s(1, static_cast<char>(c));
    const std::string out = scalar(std::string_view(s));
    EXPECT_EQ(out.size(), 8U) << "char " << c << ": " << out;
    EXPECT_TRUE(isValidJson(out)) << "char " << c << ": " << out;
  }
}

TEST(JsonWriter, PassesPrintableAsciiAndUtf8Through) {
  EXPECT_EQ(scalar("a/b ~\x7f"), "\"a/b ~\x7f\"");
  EXPECT_EQ(scalar("gr\xc3\xbcn"), "\"gr\xc3\xbcn\"");
}

TEST(JsonWriter, EscapesKeysToo) {
  JsonWriter w;
  w.beginObject().field("a\"b\n", 1).endObject();
  EXPECT_EQ(w.str(), R"({"a\"b\u000a":1})");
  EXPECT_TRUE(isValidJson(w.str()));
}

TEST(JsonWriter, NonFiniteDoublesBecomeNull) {
  EXPECT_EQ(scalar(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(scalar(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(scalar(-std::numeric_limits<double>::infinity()), "null");
  JsonWriter w;
  w.beginObject()
      .field("accuracy", std::numeric_limits<double>::quiet_NaN())
      .field("rate", 0.25)
      .endObject();
  EXPECT_EQ(w.str(), R"({"accuracy":null,"rate":0.25})");
  EXPECT_TRUE(isValidJson(w.str()));
}

TEST(JsonWriter, FiniteDoublesAreValidJsonNumbers) {
  EXPECT_EQ(scalar(0.0), "0");
  EXPECT_EQ(scalar(1.5), "1.5");
  EXPECT_EQ(scalar(-2.0), "-2");
  EXPECT_EQ(scalar(1.0 / 3.0), "0.3333333333");  // 10 significant digits
  for (const double v :
       {1e300, -1e-300, 1e-7, 123456789012.0, -0.0, 5e-324, std::numeric_limits<double>::max()}) {
    const std::string out = scalar(v);
    EXPECT_TRUE(isValidJson(out)) << v << " -> " << out;
  }
  EXPECT_EQ(scalar(1e300), "1e+300");
}

TEST(JsonWriter, IntegersAreExact) {
  EXPECT_EQ(scalar(0), "0");
  EXPECT_EQ(scalar(-17), "-17");
  EXPECT_EQ(scalar(size_t{2097152}), "2097152");
  EXPECT_EQ(scalar(std::numeric_limits<long long>::max()), "9223372036854775807");
  EXPECT_EQ(scalar(std::numeric_limits<long long>::min()), "-9223372036854775808");
  // Small unsigned types promote to int.
  EXPECT_EQ(scalar(uint8_t{200}), "200");
}

TEST(JsonWriter, BoolsAreLiterals) {
  EXPECT_EQ(scalar(true), "true");
  EXPECT_EQ(scalar(false), "false");
}

TEST(JsonWriter, StringLiteralIsAStringNotABool) {
  // const char* would otherwise convert to bool ahead of string_view.
  JsonWriter w;
  w.beginArray().value("x").value(static_cast<const char*>("y")).endArray();
  EXPECT_EQ(w.str(), R"(["x","y"])");
}

TEST(JsonWriter, ReportShapedOutputIsValid) {
  // The shape vision-demo writes, with awkward names and values.
  JsonWriter w;
  w.beginObject().field("command", "vision-demo").field("accuracy", 0.9899023898);
  w.key("colors").beginArray();
  for (int c = 0; c < 9; ++c) {
    std::string name = "c";
    name.append(std::to_string(c)).append(c % 3 == 0 ? "\"q\\" : "\t");
    w.beginObject()
        .field("name", name)
        .field("p_value", c == 4 ? std::numeric_limits<double>::quiet_NaN() : 0.1 * c)
        .field("samples", size_t{100} * static_cast<size_t>(c))
        .field("valid", c % 2 == 0)
        .endObject();
  }
  w.endArray().endObject();
  EXPECT_TRUE(isValidJson(w.str())) << w.str();
}

}  // namespace
}  // namespace autochroma::app
