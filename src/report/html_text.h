// Text for HTML pages: escaping and short number formats.
#pragma once

#include <string>
#include <string_view>

namespace ifl::report {

// `s` with &, <, >, " and ' escaped (for element text and attribute values).
std::string HtmlEscape(std::string_view s);
// The style sheet of the report pages (inlined in each page's <style>).
extern const char* const kReportStyle;

// A number in at most `digits` significant digits ("0.0173", "987", "1.2e-05").
std::string ShortNumber(double v, int digits = 3);

}  // namespace ifl::report
