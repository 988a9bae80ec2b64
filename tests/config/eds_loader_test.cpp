#include "config/eds_loader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace jointd::config {
namespace {

const std::string kCorpus = std::string(JOINTD_SOURCE_DIR) + "/config/eds/";

std::string problems_of(const std::string& text) {
  try {
    load_eds_string(text, "d.eds");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A small EDS around `objects` (sections for 0x1000 and what the lists name).
std::string eds(const std::string& optional_list, const std::string& objects) {
  return "[DeviceInfo]\nVendorNumber=0x12\nProductNumber=34\nNrOfRXPDO=1\n"
         "[MandatoryObjects]\nSupportedObjects=1\n1=0x1000\n"
         "[1000]\nParameterName=Device type\nObjectType=0x7\nDataType=0x0007\nAccessType=ro\n"
         "DefaultValue=0x00020192\nPDOMapping=0\n" +
         optional_list + objects;
}

TEST(EdsLoader, ReadsTheCorpus) {
  for (const char* f : {"acme-ax402.eds", "nordhaven-nds2.eds", "pv408-valve.eds"}) {
    const Eds e = load_eds(kCorpus + f);
    EXPECT_GT(e.objects.size(), 80u) << f;
    ASSERT_NE(e.find(0x1000), nullptr) << f;
    ASSERT_NE(e.find(0x1018, 1), nullptr) << f;
    EXPECT_EQ(e.find(0x1018, 1)->default_value->number, e.vendor_number) << f;
    EXPECT_TRUE(e.find(0x6040)->pdo_mapping) << f;
  }
  const Eds a = load_eds(kCorpus + "acme-ax402.eds");
  EXPECT_EQ(a.vendor_name, "Acme Motion");
  EXPECT_EQ(a.product_number, 0x4020u);
  EXPECT_EQ(a.rx_pdos, 4);
  EXPECT_EQ(a.find(0x1000)->default_value->number, 0x00020192);
  EXPECT_EQ(a.find(0x1003, 8)->name, "Standard error field 8") << "CompactSubObj names";
  EXPECT_EQ(a.find(0x1003, 0)->default_value->number, 8);
  const EdsObject* cob = a.find(0x1400, 1);
  ASSERT_TRUE(cob && cob->default_value);
  EXPECT_TRUE(cob->default_value->plus_node_id);
  EXPECT_EQ(cob->default_value->at(5), 0x205);
  EXPECT_EQ(a.find(0x608F, 1)->default_value->number, 131072);
  EXPECT_EQ(a.find(0x607D, 1)->default_value->number, -2147483648LL);
  EXPECT_EQ(a.find(0x6040)->access, EdsAccess::kRww);
  EXPECT_FALSE(a.find(0x6076)->pdo_mapping);
  EXPECT_EQ(a.find(0x1008)->default_text, "AX-402 servo amplifier");
  const Eds b = load_eds(kCorpus + "nordhaven-nds2.eds");  // CRLF, "0x180+$NODEID", octal
  EXPECT_EQ(b.find(0x1800, 1)->default_value->at(3), 0x183);
  EXPECT_EQ(b.find(0x2101)->default_value->number, 0120);
  EXPECT_EQ(b.find(0x2101)->high_limit, 01750);
  EXPECT_EQ(b.find(0x6092, 1)->default_value->number, 1048576);
  EXPECT_EQ(load_eds(kCorpus + "pv408-valve.eds").find(0x6300, 1)->name,
            "Spool position set point: Value");
}

TEST(EdsLoader, ValuesAsVendorsWriteThem) {
  const Eds e = load_eds_string(eds("[OptionalObjects]\nSupportedObjects=3\n1=0x2000\n2=0x2001\n"
                                    "3=0x1014\n",
                                    "[2000]\nParameterName=a\nDataType=0x0003\nAccessType=rw\n"
                                    "DefaultValue=0xFFFE\n"
                                    "[2001]\nParameterName=b\nDataType=0x0006\nAccessType=ro\n"
                                    "DefaultValue= 017 \nLowLimit=0x0\nHighLimit=\n"
                                    "[1014]\nParameterName=EMCY\nDataType=0x0007\nAccessType=rw\n"
                                    "DefaultValue=$nodeid + 0x80\n"),
                                "d.eds");
  EXPECT_EQ(e.find(0x2000)->default_value->number, -2) << "INTEGER16 written as its bit pattern";
  EXPECT_EQ(e.find(0x2001)->default_value->number, 15);
  EXPECT_FALSE(e.find(0x2001)->high_limit);
  EXPECT_EQ(e.find(0x1014)->default_value->at(1), 0x81);
  EXPECT_EQ(e.find(0x2001)->line, 25);
  EXPECT_EQ(e.where(*e.find(0x2001)), "d.eds:25");
}

TEST(EdsLoader, EveryProblemNamesFileAndLine) {
  const std::string p = problems_of(
      eds("[OptionalObjects]\nSupportedObjects=6\n1=0x2000\n2=0x2001\n3=0x3000\n4=0x2002\n"
          "5=0x2003\n",
          "[2000]\nParameterName=a\nDataType=0x0005\nAccessType=rx\nDefaultValue=300\n"
          "[2001]\nParameterName=b\nDataType=0x0005\nAccessType=ro\nDefaultValue=$NODEID+1+2\n"
          "PDOMapping=2\n"
          "[2002]\nParameterName=c\nObjectType=0x9\nSubNumber=2\n[2002sub0]\nParameterName=n\n"
          "DataType=0x0005\nAccessType=ro\n"
          "[2003]\nParameterName=d\nDataType=0x0006\nAccessType=rw\nLowLimit=10\nHighLimit=5\n"));
  ASSERT_FALSE(p.empty());
  EXPECT_NE(p.find("d.eds:25:12: [2000] AccessType: expected ro, wo, rw, rwr, rww or const, "
                   "found rx"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("d.eds:26:14: [2000] DefaultValue: expected a value in 0..255, found 300"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("d.eds:31:14: [2001] DefaultValue"), std::string::npos) << p;
  EXPECT_NE(p.find("d.eds:32:12: [2001] PDOMapping: expected 0 or 1, found 2"), std::string::npos)
      << p;
  EXPECT_NE(p.find("d.eds:19:3: [OptionalObjects] 3: expected an object with a [3000] section"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("[2002] SubNumber: expected 2 sub-index sections, found 1"), std::string::npos)
      << p;
  EXPECT_NE(p.find("[2003] LowLimit: expected LowLimit <= HighLimit, found 10 > 5"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("SupportedObjects: expected 6 objects listed"), std::string::npos) << p;
  EXPECT_NE(problems_of("[MandatoryObjects]\n").find("d.eds:1:1: [DeviceInfo]"), std::string::npos);
  EXPECT_NE(problems_of("[DeviceInfo]\n").find("object 0x1000"), std::string::npos);
}

TEST(EdsLoader, AMissingFileIsAProblemNotACrash) {
  try {
    load_eds("/nonexistent/x.eds");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.eds"), std::string::npos);
  }
}

}  // namespace
}  // namespace jointd::config
