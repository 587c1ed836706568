// Tidy CSV files: the study's output and the input of `osvp merge` and `osvp table`.
//
// Quoting follows RFC 4180: a field is quoted when it holds a comma, a double quote, CR or LF,
// and a quote inside a quoted field is doubled. Records end with LF (the RFC's CRLF is accepted
// when reading), so the files diff cleanly and every spreadsheet, pandas and R read them.
// Reading keeps the physical line where each record starts, so every error names file and line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace osvp {

using CsvRecord = std::vector<std::string>;

// One field, quoted when it must be.
std::string csv_field(const std::string& value);
// One record with its terminating LF.
std::string csv_line(const CsvRecord& record);

// A parsed file: the header, then records that have exactly as many fields as the header.
struct CsvTable {
  std::string source;  // file name, for messages
  CsvRecord header;
  std::vector<CsvRecord> rows;
  std::vector<std::int64_t> lines;  // the line where rows[k] starts (1-based)

  // Index of column `name`, or nullopt.
  [[nodiscard]] std::optional<std::size_t> find_column(const std::string& name) const;
  // Index of column `name`; throws InputError "SOURCE:1: no column NAME" when it is missing.
  [[nodiscard]] std::size_t column(const std::string& name) const;
};

// Parses CSV text; throws InputError "SOURCE:LINE: problem" for an unterminated quote, a
// character after a closing quote, a record whose field count differs from the header's, an
// empty header or a repeated column name.
CsvTable parse_csv(const std::string& text, const std::string& source);
// Reads and parses a file (InputError if it cannot be read).
CsvTable read_csv_file(const std::string& path);

// The whole table as CSV text (header first).
std::string csv_text(const CsvRecord& header, const std::vector<CsvRecord>& rows);

}  // namespace osvp
