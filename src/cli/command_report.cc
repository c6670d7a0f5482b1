// `instructflow report tables`: the paper's tables from a results store.
//   instructflow report tables --store results.sqlite [--format md|csv|json]
//                              [--tables paper|costs|all|1,2,3,4,6,7,model-time,...]
// Prints to stdout. Exit code 0, or 2 on bad input (an unreadable store, an unknown table).
// `instructflow report episode`: the HTML page of one episode record (docs/report.md).
//   instructflow report episode runs/instructflow-unstack-seed0.json [-o report.html]
// `instructflow report html`: an index page with the paper's tables and every stored episode,
// linking one page per episode (DIR/index.html, DIR/episodes/*.html).
//   instructflow report html --store results.sqlite -o DIR [--no-pictures]
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/episode_report.h"
#include "eval/grid.h"
#include "eval/results_store.h"
#include "methods/episode_record.h"
#include "report/paper_tables.h"
#include "report/store_index_html.h"
#include "report/table_format.h"

namespace ifl::cli {

namespace {

struct ReportArgs {
  CLI::App* tables = nullptr;
  CLI::App* episode = nullptr;
  CLI::App* html_index = nullptr;
  std::string out_dir;
  bool no_pictures = false;
  std::string record;
  std::string html;
  std::string store;
  std::string format = "md";
  std::string which = "paper";
};

ReportArgs& ParsedReportArgs() {
  static ReportArgs args;
  return args;
}

int RunTables() {
  const ReportArgs& args = ParsedReportArgs();
  auto format = report::ParseTableFormat(args.format);
  if (!format) return Fail(format.error().ToString());
  auto ids = eval::ParseNameList(args.which, "table");
  if (!ids) return Fail(ids.error().ToString());
  auto store = eval::ResultsStore::Open(args.store, /*read_only=*/true);
  if (!store) return Fail(store.error().ToString());
  auto episodes = store->Summaries();
  if (!episodes) return Fail(episodes.error().ToString());
  auto tables = report::BuildTables(*episodes, *ids);
  if (!tables) return Fail(tables.error().ToString());
  fmt::print("{}", report::RenderTables(*tables, *format));
  return 0;
}

int RunEpisode() {
  const ReportArgs& args = ParsedReportArgs();
  auto record = ReadJsonFile(args.record);
  if (!record) return Fail(record.error().ToString());
  const std::filesystem::path html =
      args.html.empty() ? ReportPathFor(args.record) : std::filesystem::path(args.html);
  if (auto ok = WriteEpisodeReport(*record, html, args.record); !ok) {
    return Fail(ok.error().ToString());
  }
  fmt::print("Episode report: {}\n", html.string());
  return 0;
}

// The page name of a stored episode: the record's file name with .html, and the noise
// condition for a robustness episode.
std::string PageName(const eval::EpisodeKey& key) {
  std::filesystem::path name =
      methods::EpisodeFileName(key.method, key.task, std::uint64_t(key.seed));
  std::string stem = name.stem().string();
  if (!key.noise.IsClean()) stem += "@" + key.noise.ToString();
  for (char& c : stem) {
    if (c == '/' || c == ' ' || c == ',') c = '_';
  }
  return stem + ".html";
}

int RunHtml() {
  const ReportArgs& args = ParsedReportArgs();
  auto store = eval::ResultsStore::Open(args.store, /*read_only=*/true);
  if (!store) return Fail(store.error().ToString());
  auto rows = store->All();
  if (!rows) return Fail(rows.error().ToString());
  const std::filesystem::path dir = args.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir / "episodes", ec);
  if (ec) return Fail(fmt::format("{}: cannot create the folder: {}", dir.string(), ec.message()));
  std::vector<eval::EpisodeSummary> summaries;
  std::vector<report::IndexEntry> entries;
  for (const eval::StoredEpisode& row : *rows) {
    const std::string where = fmt::format("{}: episode {}", args.store, row.summary.key.ToString());
    auto record = ParseJson(row.record, where);
    if (!record) return Fail(record.error().ToString());
    const std::string page = "episodes/" + PageName(row.summary.key);
    if (auto ok = WriteEpisodeReport(*record, dir / page, where, !args.no_pictures); !ok) {
      return Fail(ok.error().ToString());
    }
    summaries.push_back(row.summary);
    entries.push_back({row.summary, page});
  }
  auto tables = report::BuildTables(summaries, {"paper"});
  if (!tables) return Fail(tables.error().ToString());
  const std::string name = std::filesystem::path(args.store).filename().string();
  if (auto ok = WriteFileAtomic(dir / "index.html", report::StoreIndexHtml(name, *tables, entries));
      !ok) {
    return Fail(ok.error().ToString());
  }
  fmt::print("Wrote {} episode page{} and {}\n", entries.size(), entries.size() == 1 ? "" : "s",
             (dir / "index.html").string());
  return 0;
}

}  // namespace

Command ReportCommand() {
  return Command{
      "report",
      [](CLI::App& app) {
        ReportArgs& args = ParsedReportArgs();
        CLI::App* report = app.add_subcommand(
            "report",
            "Reports: the paper's tables from a results store, the HTML page of an episode");
        report->require_subcommand(1);
        args.tables = report->add_subcommand(
            "tables",
            "Print Table 1 (success), 2 (ablations), 3 (pose noise), 4 (feedback noise), "
            "6 (feedback rounds), 7 (latency) and the cost tables");
        args.tables->add_option("--store", args.store, "Results store (SQLite)")
            ->required()
            ->check(CLI::ExistingFile);
        args.tables->add_option("--format", args.format, "md, csv or json")->capture_default_str();
        args.tables
            ->add_option("--tables", args.which,
                         "paper (1,2,3,4,6,7), costs, all, or a list of 1, 2, 3, 4, 6, 7, "
                         "model-time, "
                         "other-time, model-calls, tokens, ccsp-samples, ccsp-time")
            ->capture_default_str();
        args.episode = report->add_subcommand(
            "episode",
            "Write the HTML page of one episode record: per round the instruction graph, the "
            "program diff, CCSP statistics, pictures, diagnosis and constraint, model calls");
        args.episode->add_option("record", args.record, "episode record (JSON)")
            ->required()
            ->check(CLI::ExistingFile);
        args.episode->add_option("-o,--out", args.html,
                                 "HTML file to write (default: beside the record, .html)");
        args.html_index = report->add_subcommand(
            "html",
            "Write an index page with the paper's tables and every stored episode, linking one "
            "HTML page per episode");
        args.html_index->add_option("--store", args.store, "Results store (SQLite)")
            ->required()
            ->check(CLI::ExistingFile);
        args.html_index->add_option("-o,--out", args.out_dir, "folder for index.html and episodes/")
            ->required();
        args.html_index->add_flag("--no-pictures", args.no_pictures,
                                  "do not render the scenes (faster for large stores)");
      },
      [] {
        if (ParsedReportArgs().tables->parsed()) return RunTables();
        if (ParsedReportArgs().episode->parsed()) return RunEpisode();
        if (ParsedReportArgs().html_index->parsed()) return RunHtml();
        return Fail("report: expected a subcommand (tables, episode, html)");
      }};
}

}  // namespace ifl::cli
