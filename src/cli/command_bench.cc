// `instructflow bench merge`: combines the results stores of several shards or machines.
//   instructflow bench merge OUT IN...
// `instructflow bench import`: stores episode record files (e.g. runs/*.json of `run`).
//   instructflow bench import STORE RECORD.json...
// Rows of the same episode with identical records count once; different records for the
// same episode are conflicts: the record whose JSON text is smallest is kept (the same
// whatever the input order) and each conflict is printed. Exit code 0 (conflicts included),
// 2 on bad input. (`bench run` needs the methods module; see docs/bench.md.)
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "core/json.h"
#include "eval/episode_summary.h"
#include "eval/results_store.h"

namespace ifl::cli {

namespace {

struct BenchArgs {
  CLI::App* merge = nullptr;
  CLI::App* import = nullptr;
  std::string out;
  std::vector<std::string> inputs;
  std::string store;
  std::vector<std::string> records;
};

BenchArgs& Args() {
  static BenchArgs args;
  return args;
}

int RunMerge() {
  const BenchArgs& args = Args();
  std::vector<std::filesystem::path> inputs(args.inputs.begin(), args.inputs.end());
  auto report = eval::MergeStores(args.out, inputs);
  if (!report) return Fail(report.error().ToString());
  for (const auto& line : report->conflicts) fmt::print(stderr, "conflict: {}\n", line);
  fmt::print("merged {} store{} into {}: {} new, {} identical, {} conflict{}\n", inputs.size(),
             inputs.size() == 1 ? "" : "s", args.out, report->inserted, report->identical,
             report->conflicts.size(), report->conflicts.size() == 1 ? "" : "s");
  return 0;
}

// Every file is checked before anything is written, so a bad file stores nothing.
int RunImport() {
  const BenchArgs& args = Args();
  std::vector<std::pair<eval::EpisodeSummary, Json>> episodes;
  for (const auto& file : args.records) {
    auto record = ReadJsonFile(file);
    if (!record) return Fail(record.error().ToString());
    auto summary = eval::SummaryFromRecord(*record, file);
    if (!summary) return Fail(summary.error().ToString());
    episodes.emplace_back(std::move(*summary), std::move(*record));
  }
  auto store = eval::ResultsStore::Open(args.store);
  if (!store) return Fail(store.error().ToString());
  int inserted = 0, identical = 0, conflicts = 0;
  for (const auto& [summary, record] : episodes) {
    auto outcome = store->Insert(summary, record);
    if (!outcome) return Fail(outcome.error().ToString());
    switch (*outcome) {
      case eval::InsertOutcome::kInserted:
        ++inserted;
        break;
      case eval::InsertOutcome::kIdentical:
        ++identical;
        break;
      case eval::InsertOutcome::kConflict:
        ++conflicts;
        fmt::print(stderr, "conflict: {} is stored with another record; kept the stored one\n",
                   summary.key.ToString());
        break;
    }
  }
  fmt::print("imported {} record{} into {}: {} new, {} identical, {} conflict{}\n", episodes.size(),
             episodes.size() == 1 ? "" : "s", args.store, inserted, identical, conflicts,
             conflicts == 1 ? "" : "s");
  return 0;
}

}  // namespace

Command BenchCommand() {
  return Command{"bench",
                 [](CLI::App& app) {
                   BenchArgs& args = Args();
                   CLI::App* bench = app.add_subcommand("bench", "Benchmark results stores");
                   bench->require_subcommand(1);
                   args.merge = bench->add_subcommand(
                       "merge", "Merge results stores (shards) into OUT (created when absent)");
                   args.merge->add_option("OUT", args.out, "Output store")->required();
                   args.merge->add_option("IN", args.inputs, "Input stores")
                       ->required()
                       ->check(CLI::ExistingFile);
                   args.import = bench->add_subcommand(
                       "import", "Store episode record files (created when absent)");
                   args.import->add_option("STORE", args.store, "Results store")->required();
                   args.import->add_option("RECORD", args.records, "Episode record JSON files")
                       ->required()
                       ->check(CLI::ExistingFile);
                 },
                 [] {
                   if (Args().merge->parsed()) return RunMerge();
                   if (Args().import->parsed()) return RunImport();
                   return Fail("bench: expected a subcommand (merge, import)");
                 }};
}

}  // namespace ifl::cli
