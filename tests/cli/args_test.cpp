#include "cli/args.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace jointd::cli {
namespace {

Args make(std::vector<std::string> words) {
  return Args(std::move(words));
}

std::string usage_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no UsageError)";
}

TEST(Args, FlagsAndOptionsInBothSpellings) {
  Args a = make({"--robot", "puma560", "--terms", "--sample=0.01"});
  EXPECT_TRUE(a.flag("--terms"));
  EXPECT_FALSE(a.flag("--all-frames"));
  EXPECT_EQ(a.option("--robot"), "puma560");
  EXPECT_EQ(a.number_option("--sample", 0.5), 0.01);
  EXPECT_EQ(a.number_option("--missing", 0.5), 0.5);
  EXPECT_EQ(a.option("--other"), std::nullopt);
  EXPECT_NO_THROW(a.finish());
}

TEST(Args, ArgvConstructorTakesArgcWords) {
  const char* argv[] = {"--robot", "yg1", "extra"};
  Args a(2, argv);
  EXPECT_EQ(a.required_option("--robot"), "yg1");
  EXPECT_NO_THROW(a.finish());
}

TEST(Args, OptionValueProblems) {
  EXPECT_EQ(usage_error([] { make({"--robot"}).option("--robot"); }), "--robot needs a value");
  EXPECT_EQ(usage_error([] {
              make({"--robot", "--terms"}).option("--robot");
            }),
            "--robot needs a value, found '--terms'");
  EXPECT_EQ(usage_error([] {
              make({"--robot", "a", "--robot=b"}).option("--robot");
            }),
            "--robot given more than once");
  EXPECT_EQ(usage_error([] { make({}).required_option("--robot"); }), "missing --robot (required)");
  EXPECT_EQ(usage_error([] { make({"--terms=yes"}).flag("--terms"); }), "--terms takes no value");
  EXPECT_EQ(usage_error([] {
              make({"--terms", "--terms"}).flag("--terms");
            }),
            "--terms given more than once");
  // "--robot=" is an explicit empty value.
  EXPECT_EQ(make({"--robot="}).option("--robot"), "");
  // A name that merely starts like another is a different option.
  Args a = make({"--robots", "x"});
  EXPECT_EQ(a.option("--robot"), std::nullopt);
}

TEST(Args, NumberOption) {
  EXPECT_EQ(make({"--sample", "-0.5"}).number_option("--sample", 0), -0.5);
  EXPECT_EQ(make({"--sample", "+2e-3"}).number_option("--sample", 0), 2e-3);
  for (const char* bad : {"abc", "1.5x", "", "nan", "inf", "1e999", "0x10", " 1"}) {
    EXPECT_EQ(usage_error([&] {
                make({"--sample", bad}).number_option("--sample", 0);
              }),
              std::string("--sample: expected a finite number, found '") + bad + "'")
        << bad;
  }
}

TEST(Args, FinishRejectsUnknownOptionsWithAHint) {
  Args a = make({"--robto", "x"});
  EXPECT_EQ(a.option("--robot"), std::nullopt);
  EXPECT_EQ(usage_error([&] { a.finish(); }), "unknown option '--robto' (did you mean '--robot'?)");
  Args b = make({"--frobnicate=3"});
  b.flag("--terms");
  EXPECT_EQ(usage_error([&] { b.finish(); }), "unknown option '--frobnicate'");
}

TEST(Args, FinishRejectsUnaskedPositionals) {
  Args a = make({"--robot", "x", "stray"});
  a.option("--robot");
  EXPECT_EQ(usage_error([&] { a.finish(); }), "unexpected argument 'stray'");
}

TEST(Args, PositionalsAndDoubleDash) {
  Args a = make({"in.jsonl", "--robot", "x", "-", "--", "--literal", "-5"});
  EXPECT_EQ(a.option("--robot"), "x");
  EXPECT_EQ(a.positional(1), "-");
  EXPECT_EQ(a.positional(0), "in.jsonl");
  EXPECT_EQ(a.positional(2), "--literal");
  EXPECT_EQ(a.positional(3), "-5");
  EXPECT_EQ(a.positional(4), std::nullopt);
  EXPECT_FALSE(a.flag("--literal"));  // after "--": not an option
  EXPECT_NO_THROW(a.finish());
}

TEST(Args, NegativeNumbersAreValuesNotOptions) {
  Args a = make({"--offset", "-1.5", "-.5"});
  EXPECT_EQ(a.number_option("--offset", 0), -1.5);
  EXPECT_EQ(a.positional(0), "-.5");
  EXPECT_NO_THROW(a.finish());
}

TEST(Args, WantsHelp) {
  EXPECT_TRUE(make({"--robot", "x", "--help"}).wants_help());
  EXPECT_TRUE(make({"-h"}).wants_help());
  EXPECT_FALSE(make({"--", "--help"}).wants_help());
  EXPECT_FALSE(make({"--robot", "x"}).wants_help());
}

}  // namespace
}  // namespace jointd::cli
