#include "core/error.h"

#include <gtest/gtest.h>

namespace ifl {
namespace {

Result<int> Half(int x) {
  if (x % 2 != 0) return MakeError(ErrorCode::kInvalidArgument, "odd", "x");
  return x / 2;
}

Result<int> Quarter(int x) {
  IFL_ASSIGN_OR_RETURN(int h, Half(x));
  IFL_ASSIGN_OR_RETURN(int q, Half(h));
  return q;
}

TEST(ErrorTest, AssignOrReturnPropagates) {
  EXPECT_EQ(*Quarter(8), 2);
  auto r = Quarter(6);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().ToString(), "x: odd");
  EXPECT_EQ(r.error().WithContext("quarter").message, "quarter: odd");
}

}  // namespace
}  // namespace ifl
