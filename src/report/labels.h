// Display names and table order of tasks and methods: the paper's order and spelling first
// ("PRoC3S", "YCB-Packing"), then anything else alphabetically under its own name.
#pragma once

#include <string>
#include <vector>

namespace ifl::report {

std::string TaskLabel(const std::string& task);
std::string MethodLabel(const std::string& method);

// The distinct values sorted into table order.
std::vector<std::string> OrderTasks(std::vector<std::string> tasks);
std::vector<std::string> OrderMethods(std::vector<std::string> methods);

// Ablations of InstructFlow: method names starting with "instructflow-no-" (Table 2).
bool IsAblation(const std::string& method);
// A method run with --vision (its key ends in "~vision", methods::kVisionSuffix), and the key
// without that suffix.
bool IsVision(const std::string& method);
std::string WithoutVision(const std::string& method);

}  // namespace ifl::report
