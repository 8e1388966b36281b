// Strict JSON input: what nlohmann alone would accept silently, or throw as a non-user error.
#include "core/json_text.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace optionher {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseJsonText(text, "m.json");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonText, AcceptsOrdinaryJson) {
  EXPECT_EQ(ParseJsonText(R"({"a": [1, {"b": "x"}], "c": 1e-4})", "m.json")["a"][1]["b"], "x");
  EXPECT_EQ(ParseJsonText("\xEF\xBB\xBF{\"a\": 1}", "m.json")["a"], 1) << "a byte order mark is fine";
  // Equal keys in different objects are fine.
  EXPECT_NO_THROW(ParseJsonText(R"({"env": {"name": "a"}, "algorithm": {"name": "b"}})", "m.json"));
}

TEST(JsonText, SyntaxErrorsNameLineAndColumn) {
  EXPECT_EQ(ErrorOf("{\"a\": 1,\n  \"b\": }"),
            "m.json:2:8: invalid JSON: syntax error while parsing value - unexpected '}'; expected '[', '{', or a "
            "literal");
}

TEST(JsonText, RepeatedKeyNamesItsPathAndBothPlaces) {
  EXPECT_EQ(ErrorOf("{\"env\": \"A\",\n \"run\": {},\n \"env\": \"B\"}"),
            "m.json:3:2: 'env' is given twice in one object (at line 1, column 2 and at line 3, column 2); the "
            "second would silently replace the first: keep one");
  EXPECT_NE(ErrorOf(R"({"run": {"iterations": 3, "seeds": [0], "iterations": 5}})").find("'run.iterations' is given twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"wrappers": [{"name": "her"}, {"name": "her", "k": 1, "k": 2}]})").find("'wrappers[1].k'"),
            std::string::npos);
  // An escaped spelling of the same key is the same key.
  EXPECT_NE(ErrorOf(R"({"env": 1, "\u0065nv": 2})").find("'env' is given twice"), std::string::npos);
}

TEST(JsonText, NulByteEndsNothing) {
  const std::string text("{\"a\": 1}\0garbage", 16);
  EXPECT_EQ(ErrorOf(text), "m.json:1:9: NUL byte: the text is damaged or not JSON (nothing may follow or interrupt "
                           "the document)");
  EXPECT_NE(ErrorOf(std::string("{\"a\": \"x\0y\"}", 12)).find("NUL byte"), std::string::npos);
  EXPECT_NE(ErrorOf("{\"a\": 1} x").find("invalid JSON"), std::string::npos) << "other trailing bytes";
}

TEST(JsonText, OverflowingNumberIsAUserError) {
  EXPECT_EQ(ErrorOf("{\"run\": {\"iterations\": 1e309}}"),
            "m.json:1:24: number 1e309 is too large (the largest is about 1.8e308)");
  EXPECT_NE(ErrorOf("[-1e999]").find("number -1e999 is too large"), std::string::npos);
}

TEST(JsonText, DeepNestingIsRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_NE(ErrorOf(deep).find("nested more than 32 levels deep"), std::string::npos);
  std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(ParseJsonText(ok, "m.json"));
  EXPECT_NE(ErrorOf("{\"a\": " + std::string(40, '[') + std::string(40, ']') + "}").find("'a[0][0]"),
            std::string::npos);
}

TEST(JsonText, ParseJsonIfJsonTellsWordsFromDamagedJson) {
  EXPECT_FALSE(ParseJsonIfJson("FetchPush", "v").has_value());
  EXPECT_EQ(*ParseJsonIfJson("[1, 2]", "v"), Json::parse("[1, 2]"));
  EXPECT_THROW(ParseJsonIfJson("1e999", "v"), UserError);
  EXPECT_THROW(ParseJsonIfJson(R"({"a": 1, "a": 2})", "v"), UserError);
}

TEST(JsonText, LoadingAFolderIsAUserError) {
  EXPECT_THROW(LoadJsonFile("/"), UserError);
  EXPECT_THROW(LoadJsonFile("/no/such/file.json"), UserError);
}

}  // namespace
}  // namespace optionher
