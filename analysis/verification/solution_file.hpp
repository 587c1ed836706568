// Solutions as JSON files: what `osvp solve --out` writes and `osvp verify` reads.
//
// A solution file records the instance name, the selection (0-based columns), the status and
// bound, the back end with its options, seed and statistics, and the versions that produced it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "instances/instance.hpp"
#include "solvers/solution.hpp"

namespace osvp {

nlohmann::ordered_json solution_to_json(const Instance& instance, const Solution& solution);
// Parses a solution object; `source` names the file in error messages.
Solution solution_from_json(const nlohmann::json& json, const std::string& source);

void write_solution_file(const std::string& path, const Instance& instance,
                         const Solution& solution);
Solution read_solution_file(const std::string& path);

// Parses JSON text, turning parse errors into InputError "source:LINE: problem".
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

}  // namespace osvp
