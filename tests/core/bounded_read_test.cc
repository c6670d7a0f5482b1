#include "core/bounded_read.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace ifl {
namespace {

TEST(BoundedRead, ReadsAFileUpToTheCap) {
  const auto dir = std::filesystem::temp_directory_path() / "ifl_bounded_read_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "p.py";
  std::ofstream(file) << std::string(100, 'x');
  auto ok = ReadBoundedFile(file, 100, "program");
  ASSERT_TRUE(ok) << ok.error().ToString();
  EXPECT_EQ(ok->size(), 100u);
  auto big = ReadBoundedFile(file, 99, "program");
  ASSERT_FALSE(big);
  EXPECT_EQ(big.error().message, "larger than the 99 bytes limit for a program file");
  auto folder = ReadBoundedFile(dir, 100, "program");
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().message, "is a directory, not a program file");
  EXPECT_EQ(folder.error().where, dir.string());
  EXPECT_EQ(ReadBoundedFile(dir / "missing.py", 100, "program").error().message, "no such file");
  std::filesystem::remove_all(dir);
}

TEST(BoundedRead, AnEndlessDeviceStopsAtTheCap) {
  auto zero = ReadBoundedFile("/dev/zero", 1 << 20, "program");
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().message, "larger than the 1 MiB limit for a program file");
}

}  // namespace
}  // namespace ifl
