// The HTML report of one episode record (docs/episode-record.md): one self-contained page
// (inline CSS, SVG and PNG; no script, no network) a person reads instead of the JSON. The
// header names the task, goal, method and model; the scene pictures follow; then one section
// per round: the instruction graph (Graphviz SVG, nodes added or changed this round outlined),
// the program (its diff against the previous round and the subgoal blocks it touched), CCSP
// (samples, violation modes as bars, failing vs passing ranges of each parameter), execution
// and the goal check with pictures of the final state, the diagnosis and the constraint,
// timings and model calls; last the verdict (docs/report.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"

namespace ifl::report {

struct ReportImage {
  std::string caption;
  std::string png_base64;  // the PNG's bytes in base64, without a "data:" prefix
};

struct EpisodeImages {
  std::vector<ReportImage> scene;                 // the initial scene
  std::map<int, std::vector<ReportImage>> after;  // by round: the executed final state
  std::string note;  // why there are no pictures (shown when `scene` is empty)
};

// An error when `record` is not an episode record (no schema or no rounds array).
Status CheckEpisodeRecord(const Json& record);

// The page, or CheckEpisodeRecord's error. Fields a record lacks are left out of the page.
Result<std::string> EpisodeHtml(const Json& record, const EpisodeImages& images);

}  // namespace ifl::report
