#include "tools/jsonl.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace jointd::tools {
namespace {

using json::Value;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// Handler used by most tests: {"q": [6 numbers]} -> {"sum": Σq}.
Value sum6(const Value& line) {
  const std::vector<double> q = get_vector(line, "q", 6);
  double s = 0;
  for (double x : q) s += x;
  Value out = Value::object();
  out["sum"] = s;
  return out;
}

struct RunResult {
  int rc;
  std::vector<std::string> out;
};

RunResult run(const std::string& input, const LineHandler& h = sum6) {
  std::istringstream in(input);
  std::ostringstream out;
  const int rc = run_jsonl(in, out, h);
  return {rc, lines_of(out.str())};
}

TEST(RunJsonl, OneOutputLinePerInputLineInOrder) {
  const RunResult r = run("{\"q\":[1,2,3,4,5,6]}\n{\"q\":[0,0,0,0,0,0.5]}\n");
  EXPECT_EQ(r.rc, 0);
  ASSERT_EQ(r.out.size(), 2u);
  EXPECT_EQ(r.out[0], R"({"sum":21})");
  EXPECT_EQ(r.out[1], R"({"sum":0.5})");
}

TEST(RunJsonl, ErrorNamesLineKeyExpectedAndFound) {
  const RunResult r = run("{\"q\":[1,2,3,4,5,6]}\n{\"q\":[1,2,3,4,5]}\n{\"q\":[1,2,3,4,5,6]}\n");
  EXPECT_EQ(r.rc, 1);
  ASSERT_EQ(r.out.size(), 3u);
  EXPECT_EQ(r.out[1],
            R"({"error":"line 2: key 'q': expected an array of 6 numbers, found 5 elements"})");
  EXPECT_EQ(r.out[2], R"({"sum":21})");  // the batch continues
}

TEST(RunJsonl, BadJsonAndNonObjectLinesAreErrorsForThatLine) {
  const RunResult r = run("[1,2]\n{\"q\": [1,2,3,4,5,NaN]}\n\"text\"\n{\"q\":[1,1,1,1,1,1]}\n");
  EXPECT_EQ(r.rc, 1);
  ASSERT_EQ(r.out.size(), 4u);
  EXPECT_EQ(r.out[0],
            R"({"error":"line 1: expected a JSON object, found an array of 2 elements"})");
  EXPECT_EQ(r.out[1],
            R"({"error":"line 2: invalid JSON at column 18: expected a JSON value, found 'NaN'"})");
  EXPECT_EQ(r.out[2], R"({"error":"line 3: expected a JSON object, found a string \"text\""})");
  EXPECT_EQ(r.out[3], R"({"sum":6})");
}

TEST(RunJsonl, BlankLinesAreSkippedButCounted) {
  const RunResult r = run("\n   \n\t\r\n{\"q\":[]}\n\n{\"q\":[1,1,1,1,1,1]}");  // no final newline
  EXPECT_EQ(r.rc, 1);
  ASSERT_EQ(r.out.size(), 2u);
  EXPECT_EQ(r.out[0],
            R"({"error":"line 4: key 'q': expected an array of 6 numbers, found an empty array"})");
  EXPECT_EQ(r.out[1], R"({"sum":6})");
}

TEST(RunJsonl, EmptyInputSucceedsWithNoOutput) {
  const RunResult r = run("");
  EXPECT_EQ(r.rc, 0);
  EXPECT_TRUE(r.out.empty());
}

TEST(RunJsonl, CrlfLinesWork) {
  const RunResult r = run("{\"q\":[1,2,3,4,5,6]}\r\n{\"q\":[1,2,3,4,5,6]}\r\n");
  EXPECT_EQ(r.rc, 0);
  ASSERT_EQ(r.out.size(), 2u);
  EXPECT_EQ(r.out[1], R"({"sum":21})");
}

TEST(RunJsonl, HandlerExceptionsBecomeErrorLines) {
  int calls = 0;
  const RunResult r = run("{}\n{}\n{}\n{}\n", [&](const Value&) -> Value {
    ++calls;
    if (calls == 1) throw std::runtime_error("solver diverged");
    if (calls == 2) throw 42;
    if (calls == 3) return Value(5);  // not an object: a bug, reported rather than written
    return Value::object();
  });
  EXPECT_EQ(r.rc, 1);
  ASSERT_EQ(r.out.size(), 4u);
  EXPECT_EQ(r.out[0], R"({"error":"line 1: solver diverged"})");
  EXPECT_EQ(r.out[1], R"({"error":"line 2: internal error: unknown exception"})");
  EXPECT_EQ(r.out[2],
            R"({"error":"line 3: internal error: the command produced 5 instead of an object"})");
  EXPECT_EQ(r.out[3], "{}");
}

TEST(RunJsonl, ErrorLinesAreValidJsonEvenForOddInput) {
  const RunResult r = run("{\"q\":\"\xFF\"}\n{\"\\u0001\":1}\n", [](const Value& v) -> Value {
    check_keys(v, {"q"});
    return Value::object();
  });
  ASSERT_EQ(r.out.size(), 2u);
  for (const std::string& l : r.out) {
    const std::optional<Value> v = json::parse(l);
    ASSERT_TRUE(v) << l;
    ASSERT_TRUE(v->contains("error")) << l;
  }
  EXPECT_NE(r.out[0].find("ill-formed UTF-8 byte"), std::string::npos) << r.out[0];
}

// Counts flushes, to prove each output line is flushed on its own.
class FlushCounter : public std::stringbuf {
 public:
  int syncs = 0;
  std::vector<std::string> at_sync;

 protected:
  int sync() override {
    ++syncs;
    at_sync.push_back(str());
    return 0;
  }
};

TEST(RunJsonl, FlushesAfterEveryLine) {
  std::istringstream in("{\"q\":[1,2,3,4,5,6]}\n{}\n{\"q\":[0,0,0,0,0,1]}\n");
  FlushCounter buf;
  std::ostream out(&buf);
  EXPECT_EQ(run_jsonl(in, out, sum6), 1);
  ASSERT_EQ(buf.syncs, 3);
  EXPECT_EQ(buf.at_sync[0], "{\"sum\":21}\n");
  EXPECT_EQ(lines_of(buf.at_sync[1]).size(), 2u);
}

TEST(RunJsonl, StopsWhenOutputFails) {
  std::istringstream in("{\"q\":[1,2,3,4,5,6]}\n{\"q\":[1,2,3,4,5,6]}\n");
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  int calls = 0;
  EXPECT_EQ(run_jsonl(in, out,
                      [&](const Value& v) {
                        ++calls;
                        return sum6(v);
                      }),
            1);
  EXPECT_EQ(calls, 1);
}

// ---------------------------------------------------------------------------------------------
// Input helpers

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

Value obj(const char* text) {
  std::optional<Value> v = json::parse(text);
  EXPECT_TRUE(v) << text;
  return v ? *v : Value();
}

TEST(InputHelpers, Numbers) {
  const Value v = obj(R"({"a":1.5,"b":"x","n":null})");
  EXPECT_EQ(get_number(v, "a"), 1.5);
  EXPECT_EQ(error_of([&] { get_number(v, "b"); }),
            "key 'b': expected a number, found a string \"x\"");
  EXPECT_EQ(error_of([&] { get_number(v, "c"); }), "missing key 'c': expected a number");
  EXPECT_EQ(error_of([&] { get_number(v, "n"); }), "key 'n': expected a number, found null");
  EXPECT_EQ(get_optional_number(v, "a"), 1.5);
  EXPECT_EQ(get_optional_number(v, "c"), std::nullopt);
  EXPECT_EQ(get_optional_number(v, "n"), std::nullopt);  // null = not given
  EXPECT_EQ(error_of([&] { get_optional_number(v, "b"); }),
            "key 'b': expected a number, found a string \"x\"");
}

TEST(InputHelpers, Vectors) {
  const Value v = obj(R"({"q":[1,2,3],"bad":[1,true,3],"s":{},"e":[]})");
  EXPECT_EQ(get_vector(v, "q", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(get_vector(v, "q", 0), (std::vector<double>{1, 2, 3}));
  EXPECT_TRUE(get_vector(v, "e", 0).empty());
  EXPECT_EQ(error_of([&] { get_vector(v, "q", 6); }),
            "key 'q': expected an array of 6 numbers, found 3 elements");
  EXPECT_EQ(error_of([&] { get_vector(v, "q", 1); }),
            "key 'q': expected an array of 1 number, found 3 elements");
  EXPECT_EQ(error_of([&] { get_vector(v, "bad", 3); }),
            "key 'bad' element [1]: expected a number, found true");
  EXPECT_EQ(error_of([&] { get_vector(v, "s", 0); }),
            "key 's': expected an array of numbers, found an object");
  EXPECT_EQ(error_of([&] { get_vector(v, "qd", 6); }),
            "missing key 'qd': expected an array of 6 numbers");
  EXPECT_EQ(get_optional_vector(v, "qd", 6), std::nullopt);
  EXPECT_EQ(get_optional_vector(v, "q", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(error_of([&] { get_optional_vector(v, "q", 2); }),
            "key 'q': expected an array of 2 numbers, found 3 elements");
}

TEST(InputHelpers, StringsAndBools) {
  const Value v = obj(R"({"s":"phase","n":3,"b":true})");
  EXPECT_EQ(get_string(v, "s"), "phase");
  EXPECT_EQ(error_of([&] { get_string(v, "n"); }), "key 'n': expected a string, found 3");
  EXPECT_EQ(error_of([&] { get_string(v, "x"); }), "missing key 'x': expected a string");
  EXPECT_EQ(get_optional_string(v, "x"), std::nullopt);
  EXPECT_EQ(get_optional_string(v, "s"), "phase");
  EXPECT_TRUE(get_bool(v, "b"));
  EXPECT_EQ(get_optional_bool(v, "x"), std::nullopt);
  EXPECT_EQ(error_of([&] { get_bool(v, "s"); }),
            "key 's': expected true or false, found a string \"phase\"");
}

TEST(InputHelpers, Matrices) {
  const Value v = obj(R"({"m":[[1,2,3],[4,5,6]],"short":[[1,2,3],[4,5]],"rows":[[1,2,3]],)"
                      R"("cell":[[1,2,3],[4,"5",6]],"flat":[1,2,3,4,5,6]})");
  const Eigen::MatrixXd m = get_matrix(v, "m", 2, 3);
  EXPECT_EQ(m(0, 2), 3);
  EXPECT_EQ(m(1, 0), 4);
  EXPECT_EQ(error_of([&] { get_matrix(v, "short", 2, 3); }),
            "key 'short' row [1]: expected an array of 3 numbers, found 2 elements");
  EXPECT_EQ(error_of([&] { get_matrix(v, "rows", 2, 3); }),
            "key 'rows': expected a 2x3 matrix (an array of 2 rows of 3 numbers), found 1 row");
  EXPECT_EQ(error_of([&] { get_matrix(v, "cell", 2, 3); }),
            "key 'cell' element [1][1]: expected a number, found a string \"5\"");
  EXPECT_EQ(error_of([&] { get_matrix(v, "flat", 2, 3); }),
            "key 'flat': expected a 2x3 matrix (an array of 2 rows of 3 numbers), found 6 rows");
  EXPECT_EQ(error_of([&] { get_matrix(v, "pose", 4, 4); }),
            "missing key 'pose': expected a 4x4 matrix (an array of 4 rows of 4 numbers)");
}

TEST(InputHelpers, HelpersOnANonObjectSayWhat) {
  EXPECT_EQ(error_of([] { get_number(Value(1), "a"); }), "expected a JSON object, found 1");
}

TEST(InputHelpers, CheckKeysSuggestsTheIntendedKey) {
  const Value v = obj(R"({"q":[],"q_sed":[]})");
  EXPECT_EQ(error_of([&] {
              check_keys(v, {"q", "q_seed", "flags"});
            }),
            "unknown key 'q_sed' (did you mean 'q_seed'?); known keys: q, q_seed, flags");
  EXPECT_EQ(error_of([&] { check_keys(v, {"q", "q_sed"}); }), "(no InputError)");
  EXPECT_EQ(error_of([&] { check_keys(obj(R"({"zzz":1})"), {"q"}); }),
            "unknown key 'zzz'; known keys: q");
}

// ---------------------------------------------------------------------------------------------
// Output helpers

TEST(OutputHelpers, VectorsFlatMatricesAsRows) {
  EXPECT_EQ(json::dump(to_json(std::vector<double>{1, 2.5})), "[1,2.5]");
  EXPECT_EQ(json::dump(to_json(std::vector<double>{})), "[]");
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(json::dump(to_json(m)), "[[1,2,3],[4,5,6]]");
  // A one-column MatrixXd is still a matrix (e.g. the Jacobian of a one-joint arm).
  EXPECT_EQ(json::dump(to_json(Eigen::MatrixXd::Ones(2, 1))), "[[1],[1]]");
  Eigen::VectorXd v(3);
  v << 0.5, -1, 2;
  EXPECT_EQ(json::dump(to_json(v)), "[0.5,-1,2]");
  EXPECT_EQ(json::dump(to_json(Eigen::Matrix2d::Identity())), "[[1,0],[0,1]]");
  EXPECT_EQ(json::dump(to_json(m.transpose())), "[[1,4],[2,5],[3,6]]");
  EXPECT_EQ(json::dump(to_json(Eigen::Vector3d(1, 2, 3))), "[1,2,3]");
}

TEST(OutputHelpers, RoundTripThroughInputHelpers) {
  Eigen::MatrixXd m(4, 4);
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = 0.1 * i - 0.7;
  Value line = Value::object();
  line["pose"] = to_json(m);
  const std::optional<Value> back = json::parse(json::dump(line));
  ASSERT_TRUE(back);
  EXPECT_EQ(get_matrix(*back, "pose", 4, 4), m);  // shortest round-trip doubles: exact
}

}  // namespace
}  // namespace jointd::tools
