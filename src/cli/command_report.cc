// `instructflow report tables`: the paper's tables from a results store.
//   instructflow report tables --store results.sqlite [--format md|csv|json]
//                              [--tables paper|costs|all|1,2,3,4,6,7,model-time,...]
// Prints to stdout. Exit code 0, or 2 on bad input (an unreadable store, an unknown table).
// `instructflow report episode`: the HTML page of one episode record (docs/report.md).
//   instructflow report episode runs/instructflow-unstack-seed0.json [-o report.html]
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/episode_report.h"
#include "eval/grid.h"
#include "eval/results_store.h"
#include "report/paper_tables.h"
#include "report/table_format.h"

namespace ifl::cli {

namespace {

struct ReportArgs {
  CLI::App* tables = nullptr;
  CLI::App* episode = nullptr;
  std::string record;
  std::string html;
  std::string store;
  std::string format = "md";
  std::string which = "paper";
};

ReportArgs& Args() {
  static ReportArgs args;
  return args;
}

int RunTables() {
  const ReportArgs& args = Args();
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
  const ReportArgs& args = Args();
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

}  // namespace

Command ReportCommand() {
  return Command{
      "report",
      [](CLI::App& app) {
        ReportArgs& args = Args();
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
      },
      [] {
        if (Args().tables->parsed()) return RunTables();
        if (Args().episode->parsed()) return RunEpisode();
        return Fail("report: expected a subcommand (tables, episode)");
      }};
}

}  // namespace ifl::cli
