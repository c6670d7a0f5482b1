// A table of the paper computed from stored episodes: rows are methods (robustness tables:
// method × noise condition), columns tasks, each cell a success rate or a mean ± std with its
// episode count. Built by paper_tables.h, printed by table_format.h.
#pragma once

#include <string>
#include <vector>

namespace ifl::report {

enum class CellKind { kSuccessRate, kMeanStd };

struct TableCell {
  bool present = false;  // no episodes for this (task, method): printed as "–"
  int n = 0;             // episodes behind the value
  int successes = 0;     // kSuccessRate only
  double value = 0.0;    // success rate in [0, 1], or the mean
  double std = 0.0;      // kMeanStd only (population std)
};

struct TableRow {
  std::string method;                // "proc3s"
  std::string label;                 // "PRoC3S"
  std::string condition = "clean";   // NoiseCondition::ToString ("pose=0.01"); Tables 3, 4
  std::string condition_label = {};  // "σ = 0.01", "Incorrect feedback"; Tables 3, 4
  std::vector<TableCell> cells;      // one per column
  TableCell average;                 // over the tasks present in this row (mean of the cell values)
  // Tables 3 and 4: the mean over tasks present in both rows of (the method's clean success
  // rate − this row's), in [−1, 1]; n = the tasks compared. Absent on the clean row.
  TableCell drop = {};
};

struct PaperTable {
  std::string id;     // "table1"
  std::string title;  // "Table 1: Task success rate (%) by task and method"
  CellKind kind = CellKind::kSuccessRate;
  int decimals = 2;                      // for kMeanStd
  std::string unit;                      // "s", "rounds", ...
  std::vector<std::string> tasks;        // column keys
  std::vector<std::string> task_labels;  // column headers
  std::vector<TableRow> rows;
  // Tables 3 and 4: the header of the condition column ("Noise", "Feedback") and the
  // "Avg. Drop" column; empty for the other tables.
  std::string condition_header = {};
  std::string empty_note = "no episodes";  // the Markdown body of a table without rows
};

}  // namespace ifl::report
