#include "analysis/study/study_merge.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"

namespace osvp {
namespace {

std::int64_t integer_field(const CsvTable& file, std::size_t row, std::size_t column) {
  std::int64_t v = 0;
  if (!parse_int64(file.rows[row][column], v) || v < 0)
    throw InputError(file.source, file.lines[row],
                     "column '" + file.header[column] + "' holds '" + file.rows[row][column] +
                         "', not a run index");
  return v;
}

}  // namespace

MergedStudy merge_study_csvs(const std::vector<CsvTable>& files) {
  if (files.empty()) throw InputError("merge needs at least one CSV file");
  MergedStudy out;
  const CsvTable& first = files.front();
  out.header = first.header;
  const std::size_t run_col = first.column("run");
  const std::size_t runs_col = first.column("runs");
  const std::size_t id_col = first.column("study_id");
  std::string study;  // the study_id of the first row
  std::string study_where;
  std::map<std::int64_t, std::pair<const CsvTable*, std::size_t>> by_run;
  for (const CsvTable& file : files) {
    if (file.header != first.header)
      throw InputError(file.source, 1, "the header differs from " + first.source + "'s");
    for (std::size_t k = 0; k < file.rows.size(); ++k) {
      const std::string& id = file.rows[k][id_col];
      const std::string where = file.source + ":" + std::to_string(file.lines[k]);
      if (study_where.empty()) {
        study = id;
        study_where = where;
        out.runs_in_study = integer_field(file, k, runs_col);
      } else if (id != study) {
        throw InputError(file.source, file.lines[k],
                         "study_id " + id + " differs from " + study + " (" + study_where +
                             "): not a shard of the same study");
      }
      const std::int64_t run = integer_field(file, k, run_col);
      if (run >= out.runs_in_study)
        throw InputError(file.source, file.lines[k],
                         "run " + std::to_string(run) + " is outside the study's " +
                             std::to_string(out.runs_in_study) + " runs");
      const auto [it, inserted] = by_run.emplace(run, std::make_pair(&file, k));
      if (!inserted)
        throw InputError(file.source, file.lines[k],
                         "run " + std::to_string(run) + " is already in " +
                             it->second.first->source + ":" +
                             std::to_string(it->second.first->lines[it->second.second]));
    }
  }
  for (const auto& [run, at] : by_run) out.rows.push_back(at.first->rows[at.second]);
  out.missing = out.runs_in_study - static_cast<std::int64_t>(out.rows.size());
  return out;
}

}  // namespace osvp
