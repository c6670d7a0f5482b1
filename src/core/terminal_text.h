// Text from models and model-written programs on its way to a user's terminal: control
// characters written as visible escapes, so a program cannot clear the screen, move the
// cursor or retitle the window of the person reading its output.
#pragma once

#include <string>
#include <string_view>

namespace ifl {

// `text` with C0 control bytes other than newline and tab, DEL, and the UTF-8 encodings of
// the C1 controls (U+0080..U+009F) replaced by "\xHH" / "\u00HH". Everything else, valid
// UTF-8 or not, is copied unchanged.
std::string EscapeControl(std::string_view text);

}  // namespace ifl
