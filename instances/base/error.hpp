// Errors that reach the user.
//
// Every bad input must end as one line that names the file, the line and the problem, so input
// errors carry their location as data instead of pre-formatted text; the command line prints
// them as "FILE:LINE: PROBLEM" and exits non-zero.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace osvp {

// A problem with an input (file, flag or parameter) that the user can fix.
class InputError : public std::runtime_error {
 public:
  // `line` is 1-based; 0 means "the whole file" (e.g. it does not exist).
  InputError(std::string source, std::int64_t line, const std::string& problem);
  explicit InputError(const std::string& problem);  // no file involved

  // A bad value of one named field of an options struct: `field` is its name in snake case, as
  // the study keys and the Python keywords spell it ("alpha", "object_radius"); what() is
  // "FIELD PROBLEM". The command line reports it under its flag (app/: "--object-radius").
  static InputError for_field(const std::string& field, const std::string& problem);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::int64_t line() const { return line_; }
  [[nodiscard]] const std::string& problem() const { return problem_; }
  [[nodiscard]] const std::string& field() const { return field_; }  // "" when not a field's

 private:
  std::string source_;
  std::int64_t line_ = 0;
  std::string problem_;
  std::string field_;
};

// The solve or the command was interrupted (Ctrl-C); outputs are not written.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

}  // namespace osvp
