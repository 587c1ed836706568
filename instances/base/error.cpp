#include "instances/base/error.hpp"

namespace osvp {
namespace {

std::string format_location(const std::string& source, std::int64_t line,
                            const std::string& problem) {
  if (source.empty()) return problem;
  if (line <= 0) return source + ": " + problem;
  return source + ":" + std::to_string(line) + ": " + problem;
}

}  // namespace

InputError::InputError(std::string source, std::int64_t line, const std::string& problem)
    : std::runtime_error(format_location(source, line, problem)),
      source_(std::move(source)),
      line_(line),
      problem_(problem) {}

InputError::InputError(const std::string& problem)
    : std::runtime_error(problem), problem_(problem) {}

InputError InputError::for_field(const std::string& field, const std::string& problem) {
  InputError e(field + " " + problem);
  e.problem_ = problem;
  e.field_ = field;
  return e;
}

}  // namespace osvp
