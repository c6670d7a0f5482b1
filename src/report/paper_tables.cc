#include "report/paper_tables.h"

#include <fmt/core.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "eval/metrics.h"
#include "report/labels.h"

namespace ifl::report {

namespace {

using eval::CellMetrics;
using eval::EpisodeSummary;
using eval::MeanStd;

struct CostSpec {
  std::string_view id;
  std::string_view title;
  std::string_view unit;
  int decimals;
  MeanStd CellMetrics::*field;
};

constexpr CostSpec kCosts[] = {
    {"model-time", "Model time per episode (seconds waiting for the model, mean ± std)", "s", 2,
     &CellMetrics::model_seconds},
    {"other-time",
     "Everything but the model per episode (wall − model seconds: sandbox, CCSP, twin; mean ± "
     "std)",
     "s", 2, &CellMetrics::other_seconds},
    {"model-calls", "Model calls per episode (mean ± std)", "calls", 2, &CellMetrics::model_calls},
    {"tokens", "Tokens per episode (prompt + completion, mean ± std)", "tokens", 0,
     &CellMetrics::tokens},
    {"ccsp-samples", "CCSP samples per episode (mean ± std)", "samples", 1,
     &CellMetrics::ccsp_samples},
    {"ccsp-time", "CCSP seconds per episode (mean ± std)", "s", 2, &CellMetrics::ccsp_seconds},
};

std::vector<std::string> TasksOf(std::span<const EpisodeSummary> episodes) {
  std::vector<std::string> tasks;
  for (const auto& e : episodes) tasks.push_back(e.key.task);
  return OrderTasks(std::move(tasks));
}

std::vector<std::string> MethodsOf(std::span<const EpisodeSummary> episodes,
                                   const std::function<bool(const std::string&)>& keep) {
  std::vector<std::string> methods;
  for (const auto& e : episodes) {
    if (keep(e.key.method)) methods.push_back(e.key.method);
  }
  return OrderMethods(std::move(methods));
}

// The episodes of one noise condition (Tables 1, 2, 6, 7 and the cost tables: the clean one).
std::vector<EpisodeSummary> UnderCondition(std::span<const EpisodeSummary> episodes,
                                           const eval::NoiseCondition& condition) {
  std::vector<EpisodeSummary> out;
  for (const auto& e : episodes) {
    if (e.key.noise == condition) out.push_back(e);
  }
  return out;
}

// The row of `method`: one cell per task from `cell_of`, and the average of the cells.
TableRow MakeRow(const std::string& method, const std::vector<std::string>& tasks,
                 const std::map<eval::CellKey, CellMetrics>& cells,
                 const std::function<TableCell(const CellMetrics&)>& cell_of) {
  TableRow row;
  row.method = method;
  row.label = MethodLabel(method);
  double sum = 0.0;
  int present = 0;
  for (const auto& task : tasks) {
    TableCell cell;
    if (auto it = cells.find({task, method}); it != cells.end()) cell = cell_of(it->second);
    if (cell.present) {
      sum += cell.value;
      ++present;
      row.average.n += cell.n;
      row.average.successes += cell.successes;
    }
    row.cells.push_back(cell);
  }
  if (present > 0) {
    row.average.present = true;
    row.average.value = sum / present;
  }
  return row;
}

PaperTable EmptyTable(std::string id, std::string title, CellKind kind, int decimals,
                      std::string unit, std::vector<std::string> tasks) {
  PaperTable table;
  table.id = std::move(id);
  table.title = std::move(title);
  table.kind = kind;
  table.decimals = decimals;
  table.unit = std::move(unit);
  table.tasks = std::move(tasks);
  for (const auto& t : table.tasks) table.task_labels.push_back(TaskLabel(t));
  return table;
}

// Fills a table's rows from the clean episodes: one per method, one cell per task, from
// `cell_of`.
PaperTable Build(std::string id, std::string title, CellKind kind, int decimals, std::string unit,
                 std::span<const EpisodeSummary> all_episodes,
                 const std::function<bool(const std::string&)>& keep_method,
                 const std::function<TableCell(const CellMetrics&)>& cell_of) {
  const auto episodes = UnderCondition(all_episodes, eval::NoiseCondition{});
  PaperTable table = EmptyTable(std::move(id), std::move(title), kind, decimals, std::move(unit),
                                TasksOf(episodes));
  const auto cells = eval::Aggregate(episodes);
  for (const auto& method : MethodsOf(episodes, keep_method)) {
    table.rows.push_back(MakeRow(method, table.tasks, cells, cell_of));
  }
  return table;
}

TableCell SuccessCell(const CellMetrics& c) {
  return TableCell{c.episodes > 0, c.episodes, c.successes, c.SuccessRate(), 0.0};
}

TableCell MeanStdCell(const MeanStd& m) { return TableCell{m.n > 0, m.n, 0, m.mean, m.std}; }

bool AnyMethod(const std::string&) { return true; }

// (clean success rate − row success rate), averaged over the tasks present in both rows.
TableCell Drop(const TableRow& clean, const TableRow& row) {
  TableCell drop;
  double sum = 0.0;
  for (std::size_t i = 0; i < row.cells.size(); ++i) {
    if (!clean.cells[i].present || !row.cells[i].present) continue;
    sum += clean.cells[i].value - row.cells[i].value;
    ++drop.n;
  }
  if (drop.n > 0) {
    drop.present = true;
    drop.value = sum / drop.n;
  }
  return drop;
}

// A robustness table: the columns are the tasks with an episode under a condition that
// `in_table` accepts; per method, its clean row, then one row per condition it was run
// under (in condition order), each with its average drop from the clean row.
PaperTable RobustnessTable(std::string id, std::string title, std::string header,
                           std::string empty_note, std::span<const EpisodeSummary> episodes,
                           const std::function<bool(const eval::NoiseCondition&)>& in_table,
                           const std::string& clean_label,
                           const std::function<std::string(const eval::NoiseCondition&)>& label) {
  std::vector<EpisodeSummary> noisy;
  for (const auto& e : episodes) {
    if (!e.key.noise.IsClean() && in_table(e.key.noise)) noisy.push_back(e);
  }
  PaperTable table =
      EmptyTable(std::move(id), std::move(title), CellKind::kSuccessRate, 0, "%", TasksOf(noisy));
  table.condition_header = std::move(header);
  table.empty_note = std::move(empty_note);
  for (const auto& method : MethodsOf(noisy, AnyMethod)) {
    std::set<eval::NoiseCondition> conditions;
    for (const auto& e : noisy) {
      if (e.key.method == method) conditions.insert(e.key.noise);
    }
    auto row_of = [&](const eval::NoiseCondition& condition) {
      TableRow row = MakeRow(method, table.tasks,
                             eval::Aggregate(UnderCondition(episodes, condition)), SuccessCell);
      row.condition = condition.ToString();
      row.condition_label = condition.IsClean() ? clean_label : label(condition);
      return row;
    };
    const TableRow clean = row_of(eval::NoiseCondition{});
    table.rows.push_back(clean);
    for (const auto& condition : conditions) {
      TableRow row = row_of(condition);
      row.drop = Drop(clean, row);
      table.rows.push_back(std::move(row));
    }
  }
  return table;
}

}  // namespace

PaperTable Table1Success(std::span<const EpisodeSummary> episodes) {
  return Build(
      "table1", "Table 1: Task success rate (%) by task and method", CellKind::kSuccessRate, 0, "%",
      episodes, [](const std::string& m) { return !IsAblation(m) && !IsVision(m); }, SuccessCell);
}

PaperTable Table5Vision(std::span<const EpisodeSummary> episodes) {
  std::set<std::string> with_vision;
  for (const auto& e : episodes) {
    if (IsVision(e.key.method) && e.key.noise.IsClean()) with_vision.insert(e.key.method);
  }
  // The columns: the tasks run with vision.
  std::vector<EpisodeSummary> compared;
  std::set<std::string> tasks;
  for (const auto& e : episodes) {
    if (with_vision.contains(e.key.method)) tasks.insert(e.key.task);
  }
  for (const auto& e : episodes) {
    const bool pair =
        with_vision.contains(e.key.method) || with_vision.contains(e.key.method + "~vision");
    if (pair && tasks.contains(e.key.task)) compared.push_back(e);
  }
  PaperTable table = Build("table5",
                           "Table 5: Task success rate (%) with the initial-scene picture "
                           "(--vision) and without",
                           CellKind::kSuccessRate, 0, "%", compared, AnyMethod, SuccessCell);
  table.empty_note = "no episodes with vision (bench --vision)";
  return table;
}

PaperTable VlmAgreement(std::span<const EpisodeSummary> all_episodes) {
  const auto episodes = UnderCondition(all_episodes, eval::NoiseCondition{});
  std::vector<EpisodeSummary> judged;
  for (const auto& e : episodes) {
    if (e.vlm_compared > 0) judged.push_back(e);
  }
  PaperTable table = EmptyTable("vlm",
                                "VLM goal check: agreement with the programmatic check (% of "
                                "the executions both judged; --goal-check vlm|both)",
                                CellKind::kSuccessRate, 0, "%", TasksOf(judged));
  table.empty_note = "no episodes judged by both checks (bench --goal-check both)";
  std::map<eval::CellKey, CellMetrics> cells;
  for (const auto& e : judged) {
    CellMetrics& c = cells[{e.key.task, e.key.method}];
    c.episodes += e.vlm_compared;  // a cell counts executions, not episodes
    c.successes += e.vlm_agreed;
  }
  for (const auto& method : MethodsOf(judged, AnyMethod)) {
    table.rows.push_back(MakeRow(method, table.tasks, cells, SuccessCell));
  }
  return table;
}

PaperTable Table2Ablations(std::span<const EpisodeSummary> episodes) {
  return Build(
      "table2", "Table 2: Ablations of InstructFlow (% task success)", CellKind::kSuccessRate, 0,
      "%", episodes, [](const std::string& m) { return m == "instructflow" || IsAblation(m); },
      SuccessCell);
}

PaperTable Table3PoseNoise(std::span<const EpisodeSummary> episodes) {
  return RobustnessTable(
      "table3", "Table 3: Success rate (%) under perceptual noise (Gaussian σ on object positions)",
      "Noise", "no episodes under pose noise (bench --pose-noise SIGMA)", episodes,
      [](const eval::NoiseCondition& c) { return c.feedback == eval::FeedbackNoise::kNone; },
      "No noise",
      [](const eval::NoiseCondition& c) { return fmt::format("σ = {}", c.pose_sigma); });
}

PaperTable Table4FeedbackNoise(std::span<const EpisodeSummary> episodes) {
  return RobustnessTable(
      "table4", "Table 4: Success rate (%) under incorrect and incomplete feedback", "Feedback",
      "no episodes under feedback noise (bench --feedback-noise incorrect|incomplete)", episodes,
      [](const eval::NoiseCondition& c) { return c.pose_sigma == 0.0; }, "Ideal feedback",
      [](const eval::NoiseCondition& c) {
        return c.feedback == eval::FeedbackNoise::kIncorrect ? "Incorrect feedback"
                                                             : "Incomplete feedback";
      });
}

PaperTable Table6FeedbackRounds(std::span<const EpisodeSummary> episodes) {
  return Build("table6", "Table 6: Feedback rounds per episode (mean ± std)", CellKind::kMeanStd, 2,
               "rounds", episodes, AnyMethod,
               [](const CellMetrics& c) { return MeanStdCell(c.feedback_rounds); });
}

PaperTable Table7Latency(std::span<const EpisodeSummary> episodes) {
  return Build("table7", "Table 7: Wall-clock latency per episode (seconds, mean ± std)",
               CellKind::kMeanStd, 2, "s", episodes, AnyMethod,
               [](const CellMetrics& c) { return MeanStdCell(c.wall_seconds); });
}

Result<PaperTable> CostTable(std::span<const EpisodeSummary> episodes, std::string_view id) {
  for (const auto& spec : kCosts) {
    if (spec.id != id) continue;
    auto field = spec.field;
    return Build(std::string(spec.id), std::string(spec.title), CellKind::kMeanStd, spec.decimals,
                 std::string(spec.unit), episodes, AnyMethod,
                 [field](const CellMetrics& c) { return MeanStdCell(c.*field); });
  }
  return MakeError(ErrorCode::kNotFound, fmt::format("unknown cost table '{}'", id));
}

Result<std::vector<PaperTable>> BuildTables(std::span<const EpisodeSummary> episodes,
                                            const std::vector<std::string>& ids) {
  std::vector<std::string> expanded;
  for (const auto& id : ids) {
    if (id == "paper" || id == "all") {
      bool vision = false, vlm = false;
      for (const auto& e : episodes) {
        vision = vision || IsVision(e.key.method);
        vlm = vlm || e.vlm_compared > 0;
      }
      for (const char* t : {"1", "2", "3", "4"}) expanded.emplace_back(t);
      if (vision || id == "all") expanded.emplace_back("5");
      for (const char* t : {"6", "7"}) expanded.emplace_back(t);
      if (vlm || id == "all") expanded.emplace_back("vlm");
    }
    if (id == "costs" || id == "all") {
      for (const auto& spec : kCosts) expanded.emplace_back(spec.id);
    }
    if (id != "paper" && id != "all" && id != "costs") expanded.push_back(id);
  }
  std::vector<PaperTable> tables;
  for (const auto& id : expanded) {
    if (id == "1") {
      tables.push_back(Table1Success(episodes));
    } else if (id == "2") {
      tables.push_back(Table2Ablations(episodes));
    } else if (id == "3") {
      tables.push_back(Table3PoseNoise(episodes));
    } else if (id == "4") {
      tables.push_back(Table4FeedbackNoise(episodes));
    } else if (id == "5") {
      tables.push_back(Table5Vision(episodes));
    } else if (id == "vlm") {
      tables.push_back(VlmAgreement(episodes));
    } else if (id == "6") {
      tables.push_back(Table6FeedbackRounds(episodes));
    } else if (id == "7") {
      tables.push_back(Table7Latency(episodes));
    } else {
      auto cost = CostTable(episodes, id);
      if (!cost) {
        std::string valid = "1, 2, 3, 4, 5, 6, 7, vlm";
        for (const auto& spec : kCosts) valid += fmt::format(", {}", spec.id);
        return MakeError(
            ErrorCode::kNotFound,
            fmt::format("unknown table '{}' (tables: {}; or paper, costs, all)", id, valid));
      }
      tables.push_back(std::move(*cost));
    }
  }
  return tables;
}

}  // namespace ifl::report
