// Printing paper tables: Markdown (the paper's layout, success as "90% (9/10)", means as
// "1.30 ± 0.82", missing cells "–"; Tables 3 and 4 add a condition column and "Avg. Drop"),
// CSV (long format, one line per cell, for analysis) and JSON (every cell with its count).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "report/paper_table.h"

namespace ifl::report {

enum class TableFormat { kMarkdown, kCsv, kJson };

// "md" (or "markdown"), "csv", "json".
Result<TableFormat> ParseTableFormat(std::string_view text);

std::string FormatCell(const PaperTable& table, const TableCell& cell);
// A row's average drop: "8.3%" (percentage points), "–" when absent.
std::string FormatDrop(const TableCell& drop);

std::string ToMarkdown(const PaperTable& table);
// Header "table,method,task,n,successes,value,std,condition"; value is the success rate in
// [0, 1] or the mean; std is empty for success rates; the row average has task "avg"; Tables 3
// and 4 add a "drop" line per noisy row (n = tasks compared, value = mean rate drop in
// [−1, 1]); condition is the row's NoiseCondition ("clean", "pose=0.01", "feedback=incorrect").
std::string ToCsv(const std::vector<PaperTable>& tables);
Json ToJson(const PaperTable& table);

// Every table in `format`: Markdown tables separated by blank lines, one CSV, or a JSON array.
std::string RenderTables(const std::vector<PaperTable>& tables, TableFormat format);

}  // namespace ifl::report
