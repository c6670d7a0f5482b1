// Episode records and benchmark results stores as plain Python data: read a store's rows,
// add a record to a store, check a record's required fields, and the paper's tables from a
// store or from records (eval/results_store.h, report/paper_tables.h; the calls of
// `instructflow report tables`).
#include <fmt/core.h>
#include <pybind11/stl.h>

#include "eval/episode_summary.h"
#include "eval/grid.h"
#include "eval/results_store.h"
#include "methods/episode_record.h"
#include "python/bindings.h"
#include "python/errors.h"
#include "python/json_convert.h"
#include "report/paper_tables.h"
#include "report/table_format.h"

namespace ifl::python {

namespace {

template <typename T>
Json Optional(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json SummaryJson(const eval::EpisodeSummary& s) {
  return {{"task", s.key.task},
          {"method", s.key.method},
          {"seed", s.key.seed},
          {"noise", s.key.noise.ToJson()},
          {"success", s.success},
          {"feedback_rounds", s.feedback_rounds},
          {"wall_seconds", Optional(s.wall_seconds)},
          {"model_seconds", Optional(s.model_seconds)},
          {"model_calls", Optional(s.model_calls)},
          {"prompt_tokens", Optional(s.prompt_tokens)},
          {"completion_tokens", Optional(s.completion_tokens)},
          {"ccsp_samples", Optional(s.ccsp_samples)},
          {"ccsp_seconds", Optional(s.ccsp_seconds)}};
}

py::object ReadStore(const std::string& path, bool records) {
  std::vector<eval::StoredEpisode> rows;
  {
    py::gil_scoped_release nogil;
    auto store = eval::ResultsStore::Open(path, /*read_only=*/true);
    if (!store) Raise(store.error());
    rows = Unwrap(store->All());
  }
  Json out = Json::array();
  for (const eval::StoredEpisode& row : rows) {
    Json j = SummaryJson(row.summary);
    j["finished_at"] = row.finished_at;
    if (records) {
      j["record"] =
          Unwrap(ParseJson(row.record, fmt::format("{}: {}", path, row.summary.key.ToString())));
    }
    out.push_back(std::move(j));
  }
  return ToPython(out);
}

std::string StoreInsert(const std::string& path, py::handle record_value) {
  Json record = Unwrap(FromPython(record_value, "record"));
  py::gil_scoped_release nogil;
  auto store = eval::ResultsStore::Open(path);
  if (!store) Raise(store.error());
  switch (Unwrap(store->InsertRecord(record))) {
    case eval::InsertOutcome::kInserted:
      return "inserted";
    case eval::InsertOutcome::kIdentical:
      return "identical";
    case eval::InsertOutcome::kConflict:
      return "conflict";
    case eval::InsertOutcome::kReplaced:
      return "replaced";
  }
  return "conflict";
}

std::string ReportTables(py::handle records, const std::string& store_path,
                         const std::string& tables, const std::string& format) {
  const report::TableFormat table_format = Unwrap(report::ParseTableFormat(format));
  const std::vector<std::string> ids = Unwrap(eval::ParseNameList(tables, "table"));
  std::vector<eval::EpisodeSummary> episodes;
  if (!store_path.empty()) {
    py::gil_scoped_release nogil;
    auto store = eval::ResultsStore::Open(store_path, /*read_only=*/true);
    if (!store) Raise(store.error());
    episodes = Unwrap(store->Summaries());
  } else {
    std::size_t i = 0;
    for (py::handle item : records) {
      const std::string where = fmt::format("records[{}]", i++);
      Json record = Unwrap(FromPython(item, where));
      episodes.push_back(Unwrap(eval::SummaryFromRecord(record, where)));
    }
  }
  py::gil_scoped_release nogil;
  return report::RenderTables(Unwrap(report::BuildTables(episodes, ids)), table_format);
}

}  // namespace

void BindStore(py::module_& m) {
  m.def("read_store", &ReadStore, py::arg("path"), py::arg("records"),
        "Every episode of a results store (see instructflow.read_store).");
  m.def("store_insert", &StoreInsert, py::arg("path"), py::arg("record"),
        "Adds an episode record to a results store (see instructflow.store_insert).");
  m.def("report_tables", &ReportTables, py::arg("records"), py::arg("store"), py::arg("tables"),
        py::arg("format"), "The paper's tables (see instructflow.report_tables).");
  m.def(
      "missing_record_fields",
      [](py::handle record_value) {
        return methods::MissingRecordFields(Unwrap(FromPython(record_value, "record")));
      },
      py::arg("record"), "The required fields an episode record lacks (empty: complete).");
}

}  // namespace ifl::python
