// The table of known optima of the benchmark instances (benchmarks/known-optima.tsv in the data
// root, tests/data/benchmarks/known-optima.tsv in the repository): one header line, then one line
// a benchmark with five tab- or space-separated fields
//   instance  file  format_and_costs  best_objective  status
// where `file` is relative to the table's folder, best_objective a finite number and status
// OPT (proved optimal) or any other word (the best known objective, not proved). Lines that are
// empty are skipped. The tests and the benchmarks read the table through this one parser.
#pragma once

#include <string>
#include <vector>

namespace osvp {

struct KnownOptimum {
  std::string name;  // e.g. "scp41"
  std::string file;  // e.g. "orlib/scp41.txt"
  std::string kind;  // format and costs, e.g. "weighted", "unicost"
  double best = 0;   // the optimum (proven) or the best known objective
  bool proven = false;
};

// Throws InputError naming the file and the line: a missing file, a line without five fields or
// with more, a best objective that is not a finite number.
std::vector<KnownOptimum> read_known_optima(const std::string& path);
// The same from text (for tests); `name` stands for the file in messages.
std::vector<KnownOptimum> parse_known_optima(const std::string& name, const std::string& text);

}  // namespace osvp
