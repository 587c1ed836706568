// `osvp merge`: shard CSVs of one study joined into the CSV of the whole study.
//
// Every file must have the same header and the same study_id (shards of one study), no run
// may appear twice, and the rows are sorted by their run index: the grid order, so merging
// the shards of `--shard 1/N` .. `N/N` gives the bytes of the unsharded run (time columns apart).
// A merge that does not cover every run of the study is allowed (a shard still running) and
// says how many runs are missing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/study/csv.hpp"

namespace osvp {

struct MergedStudy {
  CsvRecord header;
  std::vector<CsvRecord> rows;  // sorted by run
  std::int64_t runs_in_study = 0;
  std::int64_t missing = 0;  // runs of the study not in any file
};

// Throws InputError "FILE:LINE: problem" for a header that differs from the first file's, a
// different study_id, a run index that is not a number or appears twice (naming both places).
MergedStudy merge_study_csvs(const std::vector<CsvTable>& files);

}  // namespace osvp
