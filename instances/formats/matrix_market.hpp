// The coverage matrix in Matrix Market form, read and written by SuiteSparse's CHOLMOD.
//
// Rows of the .mtx matrix are the instance's rows, columns its columns; the pattern is written
// (`matrix coordinate pattern general`). Only the matrix is stored: reading gives unit costs and
// unit demands (0 for a row without entries). CHOLMOD reads from a FILE*; the file is read into
// memory first (the size line is checked there) and handed to CHOLMOD through fmemopen. Use it to
// hand the coverage structure to linear-algebra tools (MATLAB, SciPy, SuiteSparse itself), not as
// an instance format.
#pragma once

#include <cstdint>
#include <string>

#include "instances/instance.hpp"

namespace osvp {

// Rows need no bytes in the file (a row without entries is not listed), so their number is
// bounded by this instead of by the file's length: 4M rows, far above any real instance.
inline constexpr std::int64_t kMaxMatrixMarketRows = std::int64_t{1} << 22;

void write_matrix_market(const Instance& instance, const std::string& path);
// Throws InputError naming `path` for a missing or malformed file; the size line is checked
// against the file's length (and the rows against kMaxMatrixMarketRows) before CHOLMOD allocates.
Instance read_matrix_market(const std::string& path);
// The same from a file's content in memory; `name` is used in messages and as the instance name.
Instance read_matrix_market_text(const std::string& name, const std::string& content);

}  // namespace osvp
