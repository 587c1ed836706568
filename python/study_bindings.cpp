// Studies as rows pandas.DataFrame takes: a list of dicts, one per CSV row, keyed by column.
//
// Values are typed per column, as pandas.read_csv infers them: a column whose every non-empty
// value is an integer gives int, one whose every non-empty value is a number ("inf" included)
// gives float, any other column str; an empty field ("does not apply") is None.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>

#include "analysis/study/csv.hpp"
#include "analysis/study/study_runner.hpp"
#include "analysis/study/study_spec.hpp"
#include "instances/base/error.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"

namespace osvp::python {
namespace {

bool parse_integer(const std::string& s, std::int64_t& value) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parse_number(const std::string& s, double& value) {
  if (s == "inf" || s == "-inf") {
    value = s[0] == '-' ? -INFINITY : INFINITY;
    return true;
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size();
}

enum class ColumnType { kInteger, kNumber, kText };

ColumnType column_type(const std::vector<CsvRecord>& rows, std::size_t c) {
  ColumnType type = ColumnType::kInteger;
  for (const CsvRecord& r : rows) {
    const std::string& v = r[c];
    if (v.empty()) continue;
    std::int64_t i = 0;
    double d = 0;
    if (type == ColumnType::kInteger && parse_integer(v, i)) continue;
    if (parse_number(v, d)) {
      type = ColumnType::kNumber;
      continue;
    }
    return ColumnType::kText;
  }
  return type;
}

py::list typed_rows(const CsvRecord& header, const std::vector<CsvRecord>& rows) {
  std::vector<ColumnType> types;
  for (std::size_t c = 0; c < header.size(); ++c) types.push_back(column_type(rows, c));
  py::list out;
  for (const CsvRecord& r : rows) {
    py::dict d;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& v = r[c];
      py::object value = py::none();
      if (!v.empty()) {
        std::int64_t i = 0;
        double x = 0;
        if (types[c] == ColumnType::kInteger && parse_integer(v, i)) {
          value = py::int_(i);
        } else if (types[c] == ColumnType::kNumber && parse_number(v, x)) {
          value = py::float_(x);
        } else {
          value = py::str(v);
        }
      }
      d[py::str(header[c])] = value;
    }
    out.append(d);
  }
  return out;
}

}  // namespace

void register_study(py::module_& m) {
  m.def(
      "read_study_csv",
      [](const std::string& path) {
        const CsvTable table =
            run_interruptible([&](const std::atomic<bool>*) { return read_csv_file(path); });
        return typed_rows(table.header, table.rows);
      },
      py::arg("path"), R"doc(
Reads a study CSV (`osvp study -o`, `osvp merge`) as a list of dicts, one per row:
pandas.DataFrame(osvp.read_study_csv(path)). ValueError names the file and line of a malformed
record.)doc");
  m.def(
      "study",
      [](const py::dict& spec, int jobs) {
        if (jobs < 1) throw InputError("jobs must be at least 1");
        const nlohmann::json json = python_to_json(spec);
        const StudySpec parsed = study_spec_from_json(json, StudySource{});
        const StudyResult result = run_interruptible([&](const std::atomic<bool>* interrupt) {
          StudyRunOptions options;
          options.jobs = jobs;
          options.interrupt = interrupt;
          return run_study(parsed, options);
        });
        return typed_rows(result.header, result.rows);
      },
      py::arg("spec"), py::kw_only(), py::arg("jobs") = 1, R"doc(
Runs a study, as `osvp study`, and returns its rows (the CSV's columns; see docs/studies.md):
`spec` holds the keys of a study file, e.g. {"objects": ["scp41.txt"], "solvers": ["greedy",
"exact"], "alphas": [1], "beta_modes": ["none"]}. With jobs > 1, runs go in forked processes.
pandas.DataFrame(osvp.study(spec)) is the table.)doc");
}

}  // namespace osvp::python
