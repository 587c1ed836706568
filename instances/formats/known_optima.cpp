#include "instances/formats/known_optima.hpp"

#include <cstdint>
#include <sstream>

#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"

namespace osvp {

std::vector<KnownOptimum> parse_known_optima(const std::string& name, const std::string& text) {
  std::istringstream in(text);
  std::vector<KnownOptimum> out;
  std::string line;
  std::int64_t number = 0;
  while (std::getline(in, line)) {
    if (++number == 1) continue;  // the header
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string field; fields >> field;) f.push_back(field);
    if (f.empty()) continue;
    if (f.size() != 5)
      throw InputError(name, number,
                       "expected 5 fields (instance, file, format_and_costs, best_objective, "
                       "status), got " +
                           std::to_string(f.size()));
    KnownOptimum k{f[0], f[1], f[2], 0, f[4] == "OPT"};
    if (!parse_finite_double(f[3], k.best))
      throw InputError(name, number, "best_objective '" + f[3] + "' is not a finite number");
    out.push_back(std::move(k));
  }
  return out;
}

std::vector<KnownOptimum> read_known_optima(const std::string& path) {
  return parse_known_optima(path, read_text_file(path));
}

}  // namespace osvp
