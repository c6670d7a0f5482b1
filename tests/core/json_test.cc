#include "core/json.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace ifl {
namespace {

TEST(JsonTest, ParseErrorIsLocated) {
  auto r = ParseJson("{\n  \"a\": 1,\n  \"b\": [1, 2,, 3]\n}", "plan.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kParse);
  EXPECT_EQ(r.error().where, "plan.json:3:14");
}

// fuzz/scene_json crash-2aba806e: nlohmann's parse() throws out_of_range, not parse_error, for
// a number beyond a double; it terminated every reader of a scene, graph or transcript.
TEST(JsonTest, NumberBeyondADoubleIsALocatedError) {
  auto r = ParseJson("{\"objects\": [\n  {\"pose\": [0.34901e60784313724, 0]}]}", "scene.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kParse);
  EXPECT_EQ(r.error().where, "scene.json:2:13");
  EXPECT_NE(r.error().message.find("number overflow"), std::string::npos) << r.error().message;
  EXPECT_FALSE(ParseOrderedJson("-1e400", "t").has_value());
  EXPECT_TRUE(ParseJson("1e308", "t").has_value());
}

TEST(JsonTest, ParsesValidText) {
  auto r = ParseJson(R"({"x": [1, 2]})", "t");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ((*r)["x"][1], 2);
}

TEST(JsonTest, FieldReportsMissingAndWrongType) {
  const Json j = {{"x", "str"}};
  auto missing = Field<double>(j, "y", "scene.objects[0]");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().ToString(), "scene.objects[0]: missing field 'y'");
  auto wrong = Field<double>(j, "x", "w");
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("wrong type"), std::string::npos);
}

TEST(JsonTest, AtomicWriteReplacesAndReadBack) {
  const auto dir = std::filesystem::temp_directory_path() / "ifl_json_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "out.json";
  ASSERT_TRUE(WriteFileAtomic(path, "first"));
  ASSERT_TRUE(WriteFileAtomic(path, "second"));
  auto text = ReadFile(path);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, "second");
  // no temporary left behind
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(JsonTest, ReadMissingFileIsNotFound) {
  auto r = ReadFile("/nonexistent/ifl/file.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kNotFound);
}

}  // namespace
}  // namespace ifl
