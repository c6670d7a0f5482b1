#include "report/labels.h"

#include <algorithm>
#include <map>

#include "eval/grid.h"

namespace ifl::report {

namespace {

// Methods in the order of the paper's tables, with their printed names.
const std::vector<std::pair<std::string, std::string>>& KnownMethods() {
  static const std::vector<std::pair<std::string, std::string>> methods = {
      {"llm3", "LLM³"},
      {"llm3-nf", "LLM³ (no feedback)"},
      {"llm3-gaussian", "LLM³ + Gaussian"},
      {"cap", "CaP"},
      {"cap-gaussian", "CaP + Gaussian"},
      {"proc3s", "PRoC3S"},
      {"proc3s-nf", "PRoC3S (no feedback)"},
      {"instructflow", "InstructFlow"},
      {"instructflow-no-planner", "InstructFlow w/o Planner Agent"},
      {"instructflow-no-constraint", "InstructFlow w/o Constraint Agent"},
  };
  return methods;
}

const std::map<std::string, std::string>& KnownTaskLabels() {
  static const std::map<std::string, std::string> labels = {{"ycb-packing", "YCB-Packing"},
                                                            {"ycb-stacking", "YCB-Stacking"}};
  return labels;
}

template <typename RankFn>
std::vector<std::string> SortByRank(std::vector<std::string> names, RankFn rank) {
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  std::stable_sort(names.begin(), names.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return names;
}

}  // namespace

std::string TaskLabel(const std::string& task) {
  if (auto it = KnownTaskLabels().find(task); it != KnownTaskLabels().end()) return it->second;
  std::string label = task;
  if (!label.empty() && label[0] >= 'a' && label[0] <= 'z') label[0] = char(label[0] - 'a' + 'A');
  return label;
}

bool IsVision(const std::string& method) { return method.ends_with("~vision"); }

std::string WithoutVision(const std::string& method) {
  return IsVision(method) ? method.substr(0, method.size() - std::string_view("~vision").size())
                          : method;
}

std::string MethodLabel(const std::string& method) {
  if (IsVision(method)) return MethodLabel(WithoutVision(method)) + " (w/ vision)";
  for (const auto& [name, label] : KnownMethods()) {
    if (name == method) return label;
  }
  return method;
}

std::vector<std::string> OrderTasks(std::vector<std::string> tasks) {
  const auto& paper = eval::PaperTasks();
  return SortByRank(std::move(tasks), [&](const std::string& t) {
    for (std::size_t i = 0; i < paper.size(); ++i) {
      if (paper[i].name == t) return i;
    }
    return paper.size();
  });
}

std::vector<std::string> OrderMethods(std::vector<std::string> methods) {
  const auto& known = KnownMethods();
  // A method's vision variant right after it.
  return SortByRank(std::move(methods), [&](const std::string& m) {
    const std::string base = WithoutVision(m);
    const std::size_t vision = IsVision(m) ? 1 : 0;
    for (std::size_t i = 0; i < known.size(); ++i) {
      if (known[i].first == base) return 2 * i + vision;
    }
    return 2 * known.size() + vision;
  });
}

bool IsAblation(const std::string& method) { return method.starts_with("instructflow-no-"); }

}  // namespace ifl::report
