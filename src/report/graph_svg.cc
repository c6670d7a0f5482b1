#include "report/graph_svg.h"

#include <fmt/format.h>
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <cstdlib>
#include <mutex>

namespace ifl::report {

namespace {

std::string DotQuote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Graphviz keeps global state (its error level and buffers): one layout at a time.
std::mutex& GraphvizMutex() {
  static std::mutex m;
  return m;
}

// One Graphviz context for the process, never freed: the text layout plugin caches font data
// across contexts, so a layout in a second context read the font name the first context's
// gvFreeContext had freed (ASan: heap-use-after-free in textspan_size, from the episode
// report of `run`). Call with GraphvizMutex held.
GVC_t* GraphvizContext() {
  static GVC_t* const gvc = gvContext();
  return gvc;
}

}  // namespace

std::string MarkNodes(std::string_view dot, const std::vector<std::string>& added,
                      const std::vector<std::string>& changed) {
  const std::size_t close = dot.rfind('}');
  if (close == std::string_view::npos) return std::string(dot);
  std::string out(dot.substr(0, close));
  for (const std::string& id : added) {
    out += fmt::format("  {} [color=\"#2ca02c\", penwidth=3];\n", DotQuote(id));
  }
  for (const std::string& id : changed) {
    out += fmt::format("  {} [color=\"#ff7f0e\", penwidth=3];\n", DotQuote(id));
  }
  out += dot.substr(close);
  return out;
}

Result<std::string> DotToSvg(std::string_view dot) {
  std::lock_guard lock(GraphvizMutex());
  agseterr(AGMAX);  // warnings (fonts, sizes) would go to stderr; errors come back below
  const std::string text(dot);
  Agraph_t* graph = agmemread(text.c_str());
  if (graph == nullptr) {
    char* last = aglasterr();  // the caller's to free (LeakSanitizer)
    const std::string message = last != nullptr ? std::string(": ") + last : std::string();
    std::free(last);
    return MakeError(ErrorCode::kParse,
                     fmt::format("Graphviz could not read the DOT text{}", message));
  }
  GVC_t* gvc = GraphvizContext();
  std::string svg;
  Status status;
  if (gvLayout(gvc, graph, "dot") != 0) {
    status = MakeError(ErrorCode::kInternal, "Graphviz could not lay out the graph");
  } else {
    char* data = nullptr;
    unsigned int length = 0;
    if (gvRenderData(gvc, graph, "svg", &data, &length) != 0 || data == nullptr) {
      status = MakeError(ErrorCode::kInternal, "Graphviz could not render SVG");
    } else {
      svg.assign(data, length);
      gvFreeRenderData(data);
    }
    gvFreeLayout(gvc, graph);
  }
  agclose(graph);
  if (!status) return std::unexpected(status.error());
  const std::size_t start = svg.find("<svg");
  if (start == std::string::npos) {
    return MakeError(ErrorCode::kInternal, "Graphviz's output has no <svg> element");
  }
  return svg.substr(start);
}

}  // namespace ifl::report
