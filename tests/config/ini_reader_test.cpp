#include "config/ini_reader.hpp"

#include <gtest/gtest.h>

namespace jointd::config {
namespace {

TEST(IniReader, SectionsAndKeysInAnyCaseWithTheirLines) {
  Diagnostics diag("x.eds");
  const IniFile f = parse_ini(
      "\xEF\xBB\xBF; comment\r\n[FileInfo]\r\nFileName = a.eds \r\n\r\n[1018sub4]\r\n"
      "ParameterName=Serial number\r\nDefaultValue=0x0\r\n",
      diag);
  ASSERT_TRUE(diag.empty());
  ASSERT_EQ(f.sections.size(), 2u);
  const IniSection* s = f.find("1018SUB4");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->line, 5);
  const IniEntry* e = s->find("parametername");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, "Serial number");
  EXPECT_EQ(e->line, 6);
  EXPECT_EQ(e->value_column, 15);
  EXPECT_EQ(f.find("fileinfo")->find("FILENAME")->value, "a.eds");
  EXPECT_EQ(f.find("nothing"), nullptr);
}

TEST(IniReader, ReportsEveryBadLineWithItsPlace) {
  Diagnostics diag("x.eds");
  const IniFile f =
      parse_ini("Orphan=1\n[A]\nk=1\nK=2\nnot an entry\n[a]\nz=3\n[B\n[C]\n=5\nok=6\n", diag);
  ASSERT_FALSE(diag.empty());
  std::string all;
  try {
    diag.throw_if_any();
  } catch (const ConfigError& e) {
    all = e.what();
  }
  EXPECT_NE(all.find("x.eds:1:1: line 1: expected an entry inside a [section], found Orphan=1"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("x.eds:4:1: [A] K: expected each key once per section, found it again "
                     "(first at line 3)"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("x.eds:5:1"), std::string::npos) << all;
  EXPECT_NE(all.find("x.eds:6:1: [a]: expected each section once"), std::string::npos) << all;
  EXPECT_NE(all.find("x.eds:8:1: line 8: expected a section header [NAME], found [B"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("x.eds:10:1"), std::string::npos) << all;
  // The rest is still read: [A]'s first k, [C]'s ok.
  EXPECT_EQ(f.find("A")->find("k")->value, "1");
  EXPECT_EQ(f.find("C")->find("ok")->value, "6");
  EXPECT_EQ(f.find("A")->find("z"), nullptr) << "the repeated section's entries are not merged";
}

}  // namespace
}  // namespace jointd::config
