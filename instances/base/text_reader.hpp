// A whitespace-token reader over a whole text file, tracking line numbers for error messages.
//
// The instance files are read once and can hold 10^5 rows, so the file is read into memory in
// one piece and tokens are parsed with std::from_chars (no locale, no streams). Every failure
// throws InputError with the file name and the line of the offending token.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace osvp {

class TextReader {
 public:
  // Reads `path` entirely. Throws InputError if it cannot be opened or read.
  explicit TextReader(const std::string& path);
  // Reads from a string (for tests and fuzzing); `name` is used in messages.
  TextReader(std::string name, std::string content);

  [[nodiscard]] const std::string& name() const { return name_; }
  // Line of the token returned last (1-based), or of the current position before any token.
  [[nodiscard]] std::int64_t line() const { return token_line_; }
  [[nodiscard]] std::size_t size_bytes() const { return text_.size(); }
  [[nodiscard]] std::size_t bytes_left() const { return text_.size() - pos_; }

  // True when only whitespace remains.
  [[nodiscard]] bool at_end();
  // Next whitespace-delimited token; throws "unexpected end of file while reading <what>".
  std::string_view token(std::string_view what);
  // The token after skipping spaces but not newlines, or empty at the end of the line.
  std::string_view token_on_line();
  // The rest of the current line after skipping leading spaces (without the newline).
  std::string_view rest_of_line();
  // Skips to the start of the next line.
  void skip_line();
  // Skips whitespace and lines whose first non-space character is '#'.
  void skip_comments();

  std::int64_t integer(std::string_view what);
  // An integer in [lo, hi]; the message names `what` and the range.
  std::int64_t integer_in(std::string_view what, std::int64_t lo, std::int64_t hi);
  // A finite double (NaN and infinity are rejected).
  double finite_double(std::string_view what);
  // Requires that `expected` is the next token.
  void keyword(std::string_view expected);
  // Requires that nothing but whitespace follows.
  void expect_end();

  [[noreturn]] void fail(const std::string& problem) const;
  [[noreturn]] void fail_at_current_line(const std::string& problem);

 private:
  void skip_whitespace();
  std::string name_;
  std::string text_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 1;        // line of pos_
  std::int64_t token_line_ = 1;  // line of the last token
};

// Largest input osvp reads (any file: instance, mesh, views, study, solution): far above any
// benchmark instance or mesh osvp is meant for, and a bound on the memory an endless stream
// (/dev/zero, `yes |`) can take before it is refused.
inline constexpr std::uint64_t kMaxInputBytes = std::uint64_t{1} << 30;

// The whole content of a file, read with one open (a pipe, FIFO or device works as a file does);
// throws InputError naming it if it cannot be opened or read, is a directory or is larger than
// kMaxInputBytes, and Interrupted if a signal ends the wait for a FIFO's writer or for data.
// read_text_file also refuses a NUL byte (no text format has one), as soon as it is read.
std::string read_text_file(const std::string& path);
std::string read_file_bytes(const std::string& path);

// Parses a complete token as an integer or a finite double; false if it is not one.
bool parse_int64(std::string_view s, std::int64_t& out);
bool parse_finite_double(std::string_view s, double& out);

}  // namespace osvp
