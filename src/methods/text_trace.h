// The readable episode trace the CLI prints: per round the instruction graph (and its diff),
// the program's size and changes, a CCSP progress bar, the check result, the induced
// constraint, and at the end the episode result.
#pragma once

#include <cstdint>
#include <cstdio>

#include "methods/episode_observer.h"

namespace ifl::methods {

class TextTrace final : public EpisodeObserver {
 public:
  // `progress_bar`: redraw a bar in place (for a terminal); otherwise print 25% steps.
  explicit TextTrace(std::FILE* out, bool progress_bar = true) : out_(out), bar_(progress_bar) {}

  void OnEpisodeStart(const EpisodeSpec& spec, std::string_view method) override;
  void OnRoundStart(int round) override;
  void OnGraph(int round, const graph::InstructionGraph& graph,
               const graph::GraphDiff* diff) override;
  void OnProgram(int round, const agents::GeneratedProgram& program) override;
  void OnCcspProgress(const ccsp::CcspProgress& progress) override;
  void OnCheck(int round, const PlanCheck& check) override;
  void OnConstraint(int round, const agents::InducedConstraint& constraint) override;
  void OnNote(std::string_view text) override;
  void OnResult(const EpisodeOutcome& outcome) override;

 private:
  std::FILE* out_;
  bool bar_;
  int last_quarter_ = -1;
  std::int64_t last_completed_ = -1;
};

}  // namespace ifl::methods
