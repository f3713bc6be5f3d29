#include "app/json_writer.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include <gtest/gtest.h>

namespace app {
namespace {

TEST(cli_json_writer, EscapesStrings) {
  EXPECT_EQ(jsonQuote("plain"), "\"plain\"");
  EXPECT_EQ(jsonQuote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(jsonQuote("\n\t\r\b\f"), "\"\\n\\t\\r\\b\\f\"");
  EXPECT_EQ(jsonQuote(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  EXPECT_EQ(jsonQuote(std::string("nul\0end", 7)), "\"nul\\u0000end\"");
  EXPECT_EQ(jsonQuote("/slash"), "\"/slash\"");
}

TEST(cli_json_writer, KeepsValidUtf8AndReplacesInvalidBytes) {
  EXPECT_EQ(jsonQuote("\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa7\xb5"),
            "\"\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa7\xb5\"");
  EXPECT_EQ(jsonQuote("a\xff"
                      "b"),
            "\"a\\ufffdb\"");
  EXPECT_EQ(jsonQuote("\xc3"), "\"\\ufffd\"");                        // truncated sequence
  EXPECT_EQ(jsonQuote("\xc0\xaf"), "\"\\ufffd\\ufffd\"");             // overlong '/'
  EXPECT_EQ(jsonQuote("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");  // surrogate
}

TEST(cli_json_writer, NumbersAtFullPrecisionAndNonFiniteAsNull) {
  EXPECT_EQ(jsonNumber(0.1), "0.10000000000000001");
  EXPECT_EQ(std::strtod(jsonNumber(0.1).c_str(), nullptr), 0.1);
  EXPECT_EQ(std::strtod(jsonNumber(1.0 / 3.0).c_str(), nullptr), 1.0 / 3.0);
  EXPECT_EQ(jsonNumber(2), "2");
  EXPECT_EQ(jsonNumber(-1.5e-300), "-1.5000000000000001e-300");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(jsonNumber(-std::numeric_limits<double>::infinity()), "null");
}

TEST(cli_json_writer, NestsObjectsAndArrays) {
  JsonWriter w;
  w.beginObject();
  w.key("a").integer(1);
  w.key("b").beginArray(true).number(1.5).null().boolean(true).endArray();
  w.key("c").beginObject().key("d").string("x").endObject();
  w.key("e").beginArray().endArray();
  w.key("f").beginArray().beginArray(true).integer(1).integer(2).endArray().endArray();
  w.endObject();
  EXPECT_TRUE(w.complete());
  EXPECT_EQ(w.text(),
            "{\n"
            "  \"a\": 1,\n"
            "  \"b\": [1.5, null, true],\n"
            "  \"c\": {\n"
            "    \"d\": \"x\"\n"
            "  },\n"
            "  \"e\": [],\n"
            "  \"f\": [\n"
            "    [1, 2]\n"
            "  ]\n"
            "}\n");
}

TEST(cli_json_writer, CompactObjectStaysOnOneLine) {
  JsonWriter w;
  w.beginArray().beginObject(true).key("t").number(0.5).key("k").string("a\"b").endObject().endArray();
  EXPECT_EQ(w.text(), "[\n  {\"t\": 0.5, \"k\": \"a\\\"b\"}\n]\n");
}

TEST(cli_json_writer, EscapesKeys) {
  JsonWriter w;
  w.beginObject().key("a\"b").boolean(false).endObject();
  EXPECT_EQ(w.text(), "{\n  \"a\\\"b\": false\n}\n");
  EXPECT_FALSE(JsonWriter().complete());
}

}  // namespace
}  // namespace app
