#include "analysis/study/csv.hpp"

#include <set>

#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"

namespace osvp {

std::string csv_field(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_line(const CsvRecord& record) {
  std::string out;
  for (std::size_t k = 0; k < record.size(); ++k) {
    if (k > 0) out += ',';
    out += csv_field(record[k]);
  }
  out += '\n';
  return out;
}

std::string csv_text(const CsvRecord& header, const std::vector<CsvRecord>& rows) {
  std::string out = csv_line(header);
  for (const auto& row : rows) out += csv_line(row);
  return out;
}

std::optional<std::size_t> CsvTable::find_column(const std::string& name) const {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  return std::nullopt;
}

std::size_t CsvTable::column(const std::string& name) const {
  if (auto k = find_column(name)) return *k;
  throw InputError(source, 1, "no column '" + name + "' in the header");
}

namespace {

// A record-at-a-time RFC 4180 scanner over the whole text.
class CsvScanner {
 public:
  CsvScanner(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
  [[nodiscard]] std::int64_t line() const { return line_; }

  // The next record; a blank line is a record with one empty field.
  CsvRecord next_record() {
    CsvRecord record;
    const std::int64_t start_line = line_;
    while (true) {
      record.push_back(field(start_line));
      if (pos_ >= text_.size()) return record;
      const char c = text_[pos_];
      if (c == ',') {
        ++pos_;
        continue;
      }
      end_of_line();
      return record;
    }
  }

 private:
  std::string field(std::int64_t start_line) {
    std::string out;
    if (pos_ < text_.size() && text_[pos_] == '"') {
      ++pos_;
      while (true) {
        if (pos_ >= text_.size())
          throw InputError(source_, start_line, "unterminated quoted field (a '\"' is missing)");
        const char c = text_[pos_++];
        if (c == '"') {
          if (pos_ < text_.size() && text_[pos_] == '"') {
            out += '"';
            ++pos_;
            continue;
          }
          break;
        }
        if (c == '\n') ++line_;
        out += c;
      }
      if (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '\n' && text_[pos_] != '\r')
        throw InputError(source_, line_, "unexpected character after a closing quote");
      return out;
    }
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ',' || c == '\n' || c == '\r') break;
      if (c == '"') throw InputError(source_, line_, "a '\"' inside an unquoted field");
      out += c;
      ++pos_;
    }
    return out;
  }

  void end_of_line() {
    if (text_[pos_] == '\r') {
      ++pos_;
      if (pos_ < text_.size() && text_[pos_] != '\n')
        throw InputError(source_, line_, "a CR not followed by LF");
    }
    if (pos_ < text_.size()) ++pos_;  // the LF
    ++line_;
  }

  const std::string& text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 1;
};

}  // namespace

CsvTable parse_csv(const std::string& text, const std::string& source) {
  CsvTable table;
  table.source = source;
  CsvScanner scanner(text, source);
  if (scanner.at_end()) throw InputError(source, 1, "empty file (no header)");
  table.header = scanner.next_record();
  std::set<std::string> names;
  for (const auto& name : table.header) {
    if (name.empty()) throw InputError(source, 1, "empty column name in the header");
    if (!names.insert(name).second)
      throw InputError(source, 1, "column '" + name + "' appears twice");
  }
  while (!scanner.at_end()) {
    const std::int64_t line = scanner.line();
    CsvRecord record = scanner.next_record();
    if (record.size() != table.header.size())
      throw InputError(source, line,
                       "record has " + std::to_string(record.size()) +
                           " fields but the header has " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(record));
    table.lines.push_back(line);
  }
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  return parse_csv(read_text_file(path), path);
}

}  // namespace osvp
