#include "core/terminal_text.h"

#include <gtest/gtest.h>

namespace ifl {
namespace {

TEST(TerminalText, ControlCharactersBecomeVisibleEscapes) {
  EXPECT_EQ(EscapeControl("clear\x1b[2J\x07 done\r"), "clear\\x1b[2J\\x07 done\\x0d");
  EXPECT_EQ(EscapeControl("a\x7f"
                          "b"),
            "a\\x7fb");
  EXPECT_EQ(EscapeControl("c1 \xc2\x9b"
                          "31m"),
            "c1 \\u009b31m");  // CSI as a C1 control
}

TEST(TerminalText, NewlinesTabsAndOtherTextAreKept) {
  const std::string text = "line 1\n\tline 2 \xe2\x88\x88 [0, 1] \xc2\xb0 \xff";
  EXPECT_EQ(EscapeControl(text), text);
}

}  // namespace
}  // namespace ifl
