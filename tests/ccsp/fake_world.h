// Test doubles for CCSP: a C++ "program" behind the Grounder interface and a 2-D tabletop
// simulator with geometric rules behind PlanSimulator. They stand in for the sandboxed Python
// runtime and the MuJoCo twin in tests and benchmarks; they are not models of either.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/action.h"
#include "program/grounder.h"
#include "sim/simulator.h"

namespace ifl::ccsp::testing {

// A grounder whose gen_plan is a C++ function. Counts calls (shared across copies made by a
// factory) so tests can check the budget.
class FakeProgramGrounder final : public program::Grounder {
 public:
  using Program = std::function<Result<Plan>(const program::ParameterVector&, std::uint64_t)>;

  FakeProgramGrounder(program::ParameterDomain domain, Program program,
                      std::shared_ptr<std::atomic<std::int64_t>> calls = nullptr)
      : domain_(std::move(domain)), program_(std::move(program)), calls_(std::move(calls)) {}

  const program::ParameterDomain& domain() const override { return domain_; }
  Result<Plan> Ground(const program::ParameterVector& params, std::uint64_t call_seed) override;

 private:
  program::ParameterDomain domain_;
  Program program_;
  std::shared_ptr<std::atomic<std::int64_t>> calls_;
};

struct Disc {
  std::string name;
  double x = 0.0, y = 0.0, radius = 0.0;
};

struct Rect {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  bool Contains(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

// The world of FakeTableSimulator.
struct FakeTable {
  Rect bounds{-0.3, 0.3, -0.8, -0.2};  // the protocol's Raven table
  std::vector<Disc> blocks;            // graspable, radius = grasp tolerance
  std::vector<Disc> obstacles;         // touching one is a collision
  // When set, a place is stable only inside one of these rectangles (none: never stable).
  std::optional<std::vector<Rect>> stable_regions;
  // Extra arithmetic per step, to give benchmarks a tunable cost.
  int busy_work = 0;
};

// Skills: pick([x, y]) grasps the block whose disc contains (x, y); place([x, y]) puts the
// held block down. Checks, in order: bounds, obstacle collision, grasp feasibility /
// holding, stable region. Messages follow the twin's style ("[Twin] ...").
class FakeTableSimulator final : public sim::PlanSimulator {
 public:
  explicit FakeTableSimulator(FakeTable table,
                              std::shared_ptr<std::atomic<std::int64_t>> resets = nullptr)
      : table_(std::move(table)), resets_(std::move(resets)) {}

  void Reset() override;
  std::vector<Violation> Step(const Action& action, int index) override;

 private:
  FakeTable table_;
  std::shared_ptr<std::atomic<std::int64_t>> resets_;
  std::optional<std::string> held_;
  double sink_ = 0.0;
};

// pick(block at bx, by) then place(params[0], params[1]): the pattern of the test programs.
Plan PickPlace(double bx, double by, double px, double py);

}  // namespace ifl::ccsp::testing
