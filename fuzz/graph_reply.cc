// The planner's reply reader: the instruction graph out of a model's free text (a ```json
// fence or the first balanced JSON value), built and validated (graph/graph_json.h).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "graph/graph_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ifl::fuzz::AsText(data, size);
  auto built = ifl::graph::ParseGraphReply(text);
  if (built) {
    // What the episode does with an accepted graph next: write it back out and read it again.
    const ifl::Json json = ifl::graph::GraphToJson(built->graph);
    (void)ifl::graph::GraphFromJson(json);
  } else {
    (void)built.error().ToString();
  }
  return 0;
}
