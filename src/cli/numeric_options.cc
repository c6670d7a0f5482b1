#include "cli/numeric_options.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <string>

namespace ifl::cli {

namespace {

// A whole decimal number in [lo, hi] (no sign, no spaces, no exponent).
CLI::Validator WholeNumber(std::uint64_t lo, std::uint64_t hi, std::string what) {
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ptr != end || ec != std::errc() || v < lo || v > hi) {
          return fmt::format("expected {} from {} to {}, got '{}'", what, lo, hi, text);
        }
        return {};
      },
      fmt::format("INT in [{} - {}]", lo, hi));
}

CLI::Validator FiniteNonNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ptr != end || ec != std::errc() || !std::isfinite(v) || v < 0.0) {
          return fmt::format("expected a finite number >= 0, got '{}'", text);
        }
        return {};
      },
      "NUMBER >= 0");
}

void AddChecks(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    const std::string name = o->get_name();
    if (name == "--seed") {
      o->check(WholeNumber(0, UINT64_MAX, "a whole number"));
    } else if (name == "--budget") {
      o->check(WholeNumber(0, kMaxBudget, "a sample budget (0: the task's paper budget)"));
    } else if (name == "--threads" || name == "--jobs") {
      o->check(WholeNumber(1, kMaxThreads, "a thread count"));
    } else if (name == "--batch") {
      o->check(WholeNumber(1, kMaxBatch, "a batch size"));
    } else if (name == "--top-k") {
      o->check(WholeNumber(0, 1000, "a mode count"));
    } else if (name == "--noise") {
      o->check(FiniteNonNegative());
    }
  }
  for (CLI::App* sub : app.get_subcommands({})) AddChecks(*sub);
}

}  // namespace

void AddNumericChecks(CLI::App& app) { AddChecks(app); }

}  // namespace ifl::cli
