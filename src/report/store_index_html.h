// The index page of a results store (`report html --store S -o DIR`): the paper's tables as
// HTML tables and every stored episode with its outcome, linking to its own report page
// (episode_html.h). Self-contained like the episode pages.
#pragma once

#include <string>
#include <vector>

#include "eval/episode_summary.h"
#include "report/paper_table.h"

namespace ifl::report {

struct IndexEntry {
  eval::EpisodeSummary summary;
  std::string page;  // the episode page, relative to the index ("episodes/x.html")
};

std::string StoreIndexHtml(const std::string& store_name, const std::vector<PaperTable>& tables,
                           const std::vector<IndexEntry>& entries);

}  // namespace ifl::report
