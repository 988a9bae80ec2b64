// tools/json: nlohmann's parser in strict mode plus our refusals (duplicate keys, byte order mark,
// depth), where an error is, and the compact writer. Accept (y_) and reject (n_) cases follow the
// JSON Test Suite's idea, written here from the RFC 8259 grammar.
#include "tools/json.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace jointd::json {
namespace {

using namespace std::string_literals;

std::string nested(int depth, char open, char close) {
  return std::string(static_cast<std::size_t>(depth), open) +
         std::string(static_cast<std::size_t>(depth), close);
}

// ---------------------------------------------------------------------------------------------
// y_: must parse, and survive parse -> dump -> parse unchanged.

class Accepts : public ::testing::TestWithParam<std::string> {};

TEST_P(Accepts, ParsesAndRoundTrips) {
  ParseError err;
  const std::optional<Value> v = parse(GetParam(), &err);
  ASSERT_TRUE(v.has_value()) << GetParam() << ": " << err.message();
  const std::string text = dump(*v);
  const std::optional<Value> again = parse(text, &err);
  ASSERT_TRUE(again.has_value()) << text << ": " << err.message();
  EXPECT_EQ(*again, *v) << text;
  EXPECT_EQ(dump(*again), text);
}

INSTANTIATE_TEST_SUITE_P(
    Rfc8259, Accepts,
    ::testing::Values(
        "[]", "{}", "[null]", "[true]", "[false]", "0", "-0", "[-0]", "1", "-1", "1.5", "1e5",
        "1E5", "1e+5", "1e-5", "-1.5e-3", "[123e65]", "[0e1]", "[0E+1]", "[1E22]", "[-0.0e-0]",
        "12345678901234567890", "[1.7976931348623157e308]", "[-1.7976931348623157e308]",
        "[4.9e-324]", "[2.2250738585072014e-308]", "[1e-400]", "[-1e-99999]",
        "[0.000000000000000000000000000000000000000000001]", "\"\"", "\"abc\"", "[\"\"]", " [1] ",
        "\t\n\r [ \t\n\r1\t\n\r,\n2 ] \r\n", "\"\\u0000\"", "\"\\u001f\"", "\"\\uD834\\uDD1E\"",
        "\"\\ud834\\udd1e\"", "\"\\uDBFF\\uDFFF\"", "\"\\u00e9\\u00E9\"", "\"\\uFFFF\"",
        "\"\\u2028\\u2029\"", "\"\\\"\\\\\\/\\b\\f\\n\\r\\t\"", "\"/\"", "\"\xC3\xA9\"",
        "\"\xE2\x82\xAC\"", "\"\xF0\x9D\x84\x9E\"", "\"\xF4\x8F\xBF\xBF\"", "\"\xEF\xBB\xBF\"",
        "\"\x7F\"", "{\"\":0}", "{\"a\":[1,{\"b\":null}],\"c\":{}}", "{\"a\":1,\"A\":2}",
        "[[],[[]],{}]", "[1,\"2\",true,null,{\"x\":[]}]",
        "{\"key with spaces\":\"value with \\\"quotes\\\"\"}"));

TEST(JsonParse, AcceptsNestingExactlyAtTheLimit) {
  EXPECT_TRUE(parse(nested(kMaxDepth, '[', ']')).has_value());
  std::string objects;
  for (int i = 0; i < kMaxDepth; ++i) objects += "{\"a\":";
  objects += "1";
  objects.append(kMaxDepth, '}');
  EXPECT_TRUE(parse(objects).has_value());
}

TEST(JsonParse, ReadsValuesExactly) {
  const std::optional<Value> v =
      parse(R"({"n":-12.5e-1,"s":"a\u00e9\uD834\uDD1E\n","t":true,"z":null,"a":[0,-0.0],"i":7})");
  ASSERT_TRUE(v);
  ASSERT_TRUE(v->is_object());
  EXPECT_EQ(v->at("n").get<double>(), -1.25);
  EXPECT_EQ(v->at("s").get<std::string>(), "a\xC3\xA9\xF0\x9D\x84\x9E\n");
  EXPECT_TRUE(v->at("t").get<bool>());
  EXPECT_TRUE(v->at("z").is_null());
  EXPECT_TRUE(std::signbit(v->at("a")[1].get<double>()));
  EXPECT_TRUE(v->at("i").is_number_integer());
  EXPECT_EQ(find(*v, "missing"), nullptr);
  EXPECT_EQ(find(*v, "n"), &v->at("n"));
  EXPECT_EQ(find(Value(1), "n"), nullptr);  // not an object
  // Member order is the input order.
  ASSERT_EQ(v->size(), 6u);
  EXPECT_EQ(v->begin().key(), "n");
  EXPECT_EQ(std::prev(v->end()).key(), "i");
}

TEST(JsonParse, EscapedNulIsKeptInsideTheString) {
  const std::optional<Value> v = parse(R"("a\u0000b")");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->get<std::string>(), "a\0b"s);
  EXPECT_EQ(dump(*v), R"("a\u0000b")");
}

TEST(JsonParse, UnderflowReadsAsSignedZero) {
  const std::optional<Value> v = parse("[1e-400,-2e-500]");
  ASSERT_TRUE(v);
  EXPECT_EQ((*v)[0].get<double>(), 0.0);
  EXPECT_FALSE(std::signbit((*v)[0].get<double>()));
  EXPECT_TRUE(std::signbit((*v)[1].get<double>()));
}

// ---------------------------------------------------------------------------------------------
// n_: must be rejected, with a message naming what was expected and found.

class Rejects : public ::testing::TestWithParam<std::string> {};

TEST_P(Rejects, WithAMessage) {
  ParseError err;
  EXPECT_FALSE(parse(GetParam(), &err).has_value()) << GetParam();
  EXPECT_FALSE(err.reason.empty()) << GetParam();
  EXPECT_LE(err.offset, GetParam().size());
  EXPECT_GE(err.line, 1u);
  EXPECT_GE(err.column, 1u);
  // The error output is always valid UTF-8 JSON when dumped (here: it parses back).
  EXPECT_TRUE(parse(dump(Value(err.message()))).has_value());
}

INSTANTIATE_TEST_SUITE_P(
    Rfc8259, Rejects,
    ::testing::Values(
        // structure
        "", " ", "[", "]", "{", "}", "[1", "[1,", "[1,]", "[,1]", "[,]", "[1 2]", "[1;2]",
        "{\"a\":1", "{\"a\":1,}", "{,}", "{\"a\" 1}", "{\"a\":}", "{\"a\"}", "{a:1}", "{'a':1}",
        "{1:1}", "{\"a\":1 \"b\":2}", "['a']", "[1]x", "[1] [2]", "{} {}", "1 2", "[1]]",
        "[1] // comment", "/* c */ [1]", "[1,2,3", "\"a\" \"b\"", ":", ",",
        // literals
        "[NaN]", "[nan]", "[-NaN]", "[Infinity]", "[-Infinity]", "[+Infinity]", "[inf]", "[True]",
        "[FALSE]", "[None]", "[nul]", "[tru]", "[truex]", "[nullnull]", "[true false]",
        "[undefined]",
        // numbers
        "[+1]", "[01]", "[-01]", "[00]", "[1.]", "[.5]", "[-.5]", "[1e]", "[1e+]", "[1E-]", "[-]",
        "[- 1]", "[0x10]", "[1.e1]", "[2.e+3]", "[1e1.5]", "[-1.0.]", "[1.5e999]", "[-1e400]",
        "1e309", "[123456789e301]", "[0.1e310]", "[1_000]", "[1,000.5.]",
        // strings
        "\"abc", "\"\\\"", "\"\\x\"", "\"\\a\"", "\"\\'\"", "\"\\U0041\"", "\"\\u12\"",
        "\"\\u12G4\"", "\"\\uZZZZ\"", "\"\\u\"", "\"\\uD800\"", "\"\\uD800x\"", "\"\\uD800\\n\"",
        "\"\\uD800\\u0041\"", "\"\\uD800\\uD800\"", "\"\\uDC00\"", "\"\\uDFFF\\uD800\"", "\"a\tb\"",
        "\"a\nb\"", "\"a\rb\"", "\"a\x01\"", "\"a\x1f\"", "\"a\0b\""s, "\"\\",
        // UTF-8
        "\xEF\xBB\xBF[]", "\"\xC0\xAF\"", "\"\xC1\xBF\"", "\"\xE0\x80\xAF\"", "\"\xED\xA0\x80\"",
        "\"\xED\xBF\xBF\"", "\"\xF0\x80\x80\xAF\"", "\"\xF4\x90\x80\x80\"", "\"\xF5\x80\x80\x80\"",
        "\"\xFF\"", "\"\xFE\"", "\"\x80\"", "\"\xE2\x82\"", "\"\xE2\x82", "\"\xC3\"", "[\xC3\xA9]",
        "\xC3\xA9",
        // empty key mistakes
        "{\"a\":1,\"a\":2}", "{\"\":1,\"\":2}"));

TEST(JsonParse, RejectsNestingDeeperThanTheLimit) {
  ParseError err;
  EXPECT_FALSE(parse(nested(kMaxDepth + 1, '[', ']'), &err));
  EXPECT_EQ(err.offset, static_cast<std::size_t>(kMaxDepth));
  EXPECT_NE(err.reason.find("64"), std::string::npos) << err.message();
  std::string objects;
  for (int i = 0; i <= kMaxDepth; ++i) objects += "{\"a\":";
  objects += "1";
  objects.append(kMaxDepth + 1, '}');
  EXPECT_FALSE(parse(objects, &err));
  // Hostile depth is refused quickly.
  EXPECT_FALSE(parse(std::string(1'000'000, '['), &err));
  EXPECT_EQ(err.offset, static_cast<std::size_t>(kMaxDepth));
}

TEST(JsonParse, RejectsDuplicateKeysAlsoInLargeObjects) {
  std::string big = "{";
  for (int i = 0; i < 100; ++i) big += "\"k" + std::to_string(i) + "\":" + std::to_string(i) + ",";
  std::string ok = big + "\"last\":0}";
  EXPECT_TRUE(parse(ok).has_value());
  ParseError err;
  const std::string dup = big + "\"k57\":0}";
  EXPECT_FALSE(parse(dup, &err));
  EXPECT_EQ(err.offset, dup.find("\"k57\":0}"));  // at the second key
  EXPECT_EQ(err.reason, "a second key \"k57\" in one object (keys must be unique)");
  // Every position of the duplicate, and in nested objects (each object its own keys).
  for (int n = 1; n < 12; ++n) {
    std::string s = "{";
    for (int i = 0; i < n; ++i) s += "\"k" + std::to_string(i) + "\":0,";
    for (int j = 0; j < n; ++j) {
      EXPECT_FALSE(parse(s + "\"k" + std::to_string(j) + "\":1}").has_value()) << n << " " << j;
    }
    EXPECT_TRUE(parse(s + "\"x\":1}").has_value()) << n;
  }
  EXPECT_TRUE(parse(R"({"a":{"b":1},"b":{"a":[{"b":2},{"b":3}]}})").has_value());
  EXPECT_FALSE(parse(R"({"a":[{"b":1,"b":2}]})", &err));
  EXPECT_EQ(err.offset, 13u);
  // A key with escaped quotes: the error points at its opening quote.
  const std::string esc = R"({"a\"b":1, "a\"b":2})";
  EXPECT_FALSE(parse(esc, &err));
  EXPECT_EQ(err.offset, esc.rfind("\"a\\"));
  EXPECT_EQ(err.reason, R"(a second key "a\"b" in one object (keys must be unique))");
}

TEST(JsonParse, ErrorSaysWhereAndWhat) {
  ParseError err;
  ASSERT_FALSE(parse("[1, NaN]", &err));
  EXPECT_EQ(err.offset, 4u);
  EXPECT_EQ(err.line, 1u);
  EXPECT_EQ(err.column, 5u);
  EXPECT_EQ(err.message(), "line 1, column 5: expected a JSON value, found 'NaN'");
  // The word's start, not the byte the parser stopped at; nlohmann's context after the reason.
  ASSERT_FALSE(parse("{\"a\": tru}", &err));
  EXPECT_EQ(err.column, 7u);
  EXPECT_EQ(err.reason, "expected a JSON value, found 'tru'");

  ASSERT_FALSE(parse("{\n  \"q\": [1,\n    2,]\n}", &err));
  EXPECT_EQ(err.line, 3u);
  EXPECT_EQ(err.column, 7u);
  EXPECT_EQ(err.reason, "unexpected ']'; expected '[', '{', or a literal (in a value)");

  ASSERT_FALSE(parse("[1] x", &err));
  EXPECT_EQ(err.offset, 4u);
  EXPECT_NE(err.reason.find("expected end of input"), std::string::npos) << err.reason;

  ASSERT_FALSE(parse("[1e400]", &err));
  EXPECT_NE(err.reason.find("number overflow parsing '1e400'"), std::string::npos) << err.reason;

  ASSERT_FALSE(parse("{\"a\":1,}", &err));
  EXPECT_EQ(err.offset, 7u);
  EXPECT_NE(err.reason.find("expected string literal"), std::string::npos) << err.reason;

  ASSERT_FALSE(parse("[1,2", &err));
  EXPECT_EQ(err.offset, 4u);
  EXPECT_NE(err.reason.find("unexpected end of input"), std::string::npos) << err.reason;
}

TEST(JsonParse, StringErrorsPointAtTheCharacter) {
  ParseError err;
  ASSERT_FALSE(parse("[\"ab\tc\"]", &err));
  EXPECT_EQ(err.offset, 4u);
  EXPECT_NE(err.reason.find("control character U+0009"), std::string::npos) << err.reason;

  ASSERT_FALSE(parse(R"(["\q"])", &err));
  EXPECT_EQ(err.offset, 3u);
  EXPECT_NE(err.reason.find("forbidden character after backslash"), std::string::npos);

  ASSERT_FALSE(parse(R"(["\uDC00"])", &err));
  EXPECT_NE(err.reason.find("surrogate U+DC00..U+DFFF must follow U+D800..U+DBFF"),
            std::string::npos) << err.reason;

  ASSERT_FALSE(parse("[\"\xED\xA0\x80\"]", &err));
  EXPECT_EQ(err.offset, 3u);
  EXPECT_NE(err.reason.find("ill-formed UTF-8 byte"), std::string::npos) << err.reason;

  // Columns count characters, not bytes.
  ASSERT_FALSE(parse("[\"\xC3\xA9\xC3\xA9\", x]", &err));
  EXPECT_EQ(err.offset, 9u);
  EXPECT_EQ(err.column, 8u);

  ASSERT_FALSE(parse("\xEF\xBB\xBF{}", &err));
  EXPECT_EQ(err.offset, 0u);
  EXPECT_NE(err.reason.find("byte order mark"), std::string::npos);
}

TEST(JsonParse, NullErrorPointerIsAllowed) {
  EXPECT_FALSE(parse("[", nullptr).has_value());
  EXPECT_TRUE(parse("[]", nullptr).has_value());
}

// ---------------------------------------------------------------------------------------------
// Writer

TEST(JsonDump, IsCompactAndKeepsMemberOrder) {
  const std::string text = R"({"b":1,"a":[true,false,null],"c":"x","d":{},"e":[]})";
  const std::optional<Value> v = parse(text);
  ASSERT_TRUE(v);
  EXPECT_EQ(dump(*v), text);
  EXPECT_EQ(dump(*parse(" { \"a\" : [ 1 , 2 ] } ")), R"({"a":[1,2]})");
}

TEST(JsonDump, NumbersAreShortestRoundTripAndIntegersStayIntegers) {
  EXPECT_EQ(dump(Value(0.1)), "0.1");
  EXPECT_EQ(dump(Value(5.0)), "5");  // integral: as jointctl always printed it
  EXPECT_EQ(dump(Value(9007199254740994.0)), "9.007199254740994e+15");  // beyond 2^53: a double
  EXPECT_EQ(dump(Value(-0.0)), "-0.0");
  EXPECT_EQ(dump(Value(1e21)), "1e+21");
  EXPECT_EQ(dump(Value(1.0 / 3.0)), "0.3333333333333333");
  EXPECT_EQ(dump(Value(5e-324)), "5e-324");
  EXPECT_EQ(dump(Value(std::numeric_limits<double>::max())), "1.7976931348623157e+308");
  EXPECT_EQ(dump(Value(42)), "42");
  EXPECT_EQ(dump(Value(std::size_t{7})), "7");
  // A status stamp in ns: every digit, not 3.664e+09.
  EXPECT_EQ(dump(Value(std::int64_t{3'664'000'000})), "3664000000");
  EXPECT_EQ(dump(Value(std::int64_t{1'765'432'109'876'543'210})), "1765432109876543210");
  EXPECT_EQ(dump(Value(std::numeric_limits<std::uint64_t>::max())), "18446744073709551615");
  EXPECT_EQ(dump(*parse("[3664000000,-5,0]")), "[3664000000,-5,0]");
}

TEST(JsonDump, EveryFiniteDoubleRoundTripsBitExactly) {
  // Deterministic pseudo-random bit patterns cover all exponents, subnormals included.
  std::uint64_t x = 0x9E3779B97F4A7C15ull;
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    const double d = std::bit_cast<double>(x);
    if (!std::isfinite(d)) continue;
    const std::string text = dump(Value(d));
    const std::optional<Value> back = parse(text);
    ASSERT_TRUE(back) << text;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back->get<double>()), x) << text;
    ++checked;
  }
  EXPECT_GT(checked, 190000);
}

TEST(JsonDump, NonFiniteNumbersBecomeNull) {
  Value v = Value::array();
  v.push_back(std::numeric_limits<double>::quiet_NaN());
  v.push_back(std::numeric_limits<double>::infinity());
  v.push_back(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(dump(v), "[null,null,null]");
}

TEST(JsonDump, EscapesStrings) {
  EXPECT_EQ(dump(Value("q\"b\\s/\b\f\n\r\t\x01\x1f\x7f")), R"("q\"b\\s/\b\f\n\r\t\u0001\u001f)"
                                                           "\x7f\"");
  EXPECT_EQ(dump(Value("\xC3\xA9\xF0\x9D\x84\x9E")), "\"\xC3\xA9\xF0\x9D\x84\x9E\"");
  // Not UTF-8 (a handler's message, say): replaced so the output stays valid JSON.
  EXPECT_EQ(dump(Value("a\xFF"
                       "b\xC3")),
            "\"a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD\"");
  EXPECT_TRUE(parse(dump(Value("\xED\xA0\x80\xC0\xAF"))).has_value());
  // Keys are escaped the same way.
  Value o = Value::object();
  o["a\"b"] = 1;
  EXPECT_EQ(dump(o), R"({"a\"b":1})");
}

TEST(JsonValue, DescribeIsShort) {
  EXPECT_EQ(describe(Value()), "null");
  EXPECT_EQ(describe(Value(false)), "false");
  EXPECT_EQ(describe(Value(2.5)), "2.5");
  EXPECT_EQ(describe(Value(std::string(100, 'x'))), "a string \"" + std::string(40, 'x') + "...\"");
  EXPECT_EQ(describe(*parse("[1]")), "an array of 1 element");
  EXPECT_EQ(describe(*parse("[1,2]")), "an array of 2 elements");
  EXPECT_EQ(describe(Value::array()), "an empty array");
  EXPECT_EQ(describe(Value::object()), "an object");
}

}  // namespace
}  // namespace jointd::json
