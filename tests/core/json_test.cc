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
