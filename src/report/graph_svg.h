// The instruction graph of a round as SVG: the record's DOT export (graph/graph_dot.h) laid
// out by Graphviz (Debian's libgvc, the `dot` layout), with the nodes a round added or changed
// outlined, for the HTML episode report.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace ifl::report {

// `dot` with outlines on `added` (green) and `changed` (orange) node ids: attribute statements
// appended before the closing brace, which Graphviz merges with the node's own.
std::string MarkNodes(std::string_view dot, const std::vector<std::string>& added,
                      const std::vector<std::string>& changed);

// The <svg> element (no XML prolog or doctype), or an error naming why Graphviz refused the
// text.
Result<std::string> DotToSvg(std::string_view dot);

}  // namespace ifl::report
