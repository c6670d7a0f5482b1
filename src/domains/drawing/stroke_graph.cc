#include "domains/drawing/stroke_graph.h"

#include <algorithm>
#include <map>

namespace ifl::drawing {

StrokeGraph::StrokeGraph(const std::vector<Segment>& lines, double join_tolerance)
    : strokes_(MergeCollinear(lines, join_tolerance)),
      junctions_(ClusterEndpoints(strokes_, join_tolerance)) {}

int StrokeGraph::JunctionOf(int stroke, int end) const {
  return junctions_.junction_of_end[static_cast<std::size_t>(2 * stroke + end)];
}

Point StrokeGraph::Position(int junction) const {
  return junctions_.junctions[static_cast<std::size_t>(junction)].position;
}

int StrokeGraph::Degree(int junction) const {
  return static_cast<int>(junctions_.junctions[static_cast<std::size_t>(junction)].ends.size());
}

std::vector<std::vector<int>> StrokeGraph::Components() const {
  const std::size_t n = strokes_.size();
  std::vector<int> component(n, -1);
  std::vector<std::vector<int>> out;
  for (std::size_t start = 0; start < n; ++start) {
    if (component[start] >= 0) continue;
    const int id = static_cast<int>(out.size());
    out.push_back({});
    std::vector<int> stack = {static_cast<int>(start)};
    component[start] = id;
    while (!stack.empty()) {
      const int s = stack.back();
      stack.pop_back();
      out.back().push_back(s);
      for (int end = 0; end < 2; ++end) {
        const int j = JunctionOf(s, end);
        for (int e : junctions_.junctions[static_cast<std::size_t>(j)].ends) {
          const std::size_t other = static_cast<std::size_t>(e / 2);
          if (component[other] < 0) {
            component[other] = id;
            stack.push_back(static_cast<int>(other));
          }
        }
      }
    }
    std::sort(out.back().begin(), out.back().end());
  }
  return out;
}

std::optional<Chain> StrokeGraph::Order(const std::vector<int>& strokes, bool closed) const {
  if (strokes.empty()) return std::nullopt;
  // degree of each junction counted over the chosen strokes only
  std::map<int, std::vector<int>> at;  // junction -> strokes ending there
  for (int s : strokes) {
    if (IsLoop(s)) return std::nullopt;
    at[JunctionOf(s, 0)].push_back(s);
    at[JunctionOf(s, 1)].push_back(s);
  }
  int start = -1;
  int ends = 0;
  for (const auto& [j, list] : at) {
    if (list.size() > 2) return std::nullopt;
    if (list.size() == 1) {
      ++ends;
      if (start < 0) start = j;
    }
  }
  if (closed ? ends != 0 : ends != 2) return std::nullopt;
  if (closed) start = at.begin()->first;
  Chain chain;
  chain.junctions.push_back(start);
  std::vector<bool> used(strokes_.size(), false);
  int here = start;
  for (std::size_t step = 0; step < strokes.size(); ++step) {
    int next_stroke = -1;
    for (int s : at[here]) {
      if (!used[static_cast<std::size_t>(s)]) {
        next_stroke = s;
        break;
      }
    }
    if (next_stroke < 0) return std::nullopt;  // disconnected
    used[static_cast<std::size_t>(next_stroke)] = true;
    chain.strokes.push_back(next_stroke);
    here = JunctionOf(next_stroke, 0) == here ? JunctionOf(next_stroke, 1)
                                              : JunctionOf(next_stroke, 0);
    chain.junctions.push_back(here);
  }
  if (closed) {
    if (chain.junctions.back() != start) return std::nullopt;
    chain.junctions.pop_back();
  }
  return chain;
}

}  // namespace ifl::drawing
