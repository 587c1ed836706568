#include "python/errors.hpp"

#include <filesystem>

#include "analysis/verification/checked_solve.hpp"
#include "python/bindings.hpp"

namespace osvp::python {

bool is_file_access_error(const InputError& error) {
  if (error.source().empty() || error.line() != 0) return false;
  std::error_code ec;
  return !std::filesystem::exists(error.source(), ec) || error.problem().rfind("cannot ", 0) == 0;
}

void register_errors(py::module_& m) {
  static py::exception<CheckFailure> check_failure(m, "CheckFailure", PyExc_RuntimeError);
  check_failure.doc() =
      "The independent checker rejected a back end's result: a bug in osvp, never a property of "
      "the input.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      if (is_file_access_error(e)) {
        // An input that does not exist; an output's path does not exist before it is written.
        std::error_code ec;
        const std::string& problem = e.problem();
        const bool output = problem.find("write") != std::string::npos ||
                            problem.find("create") != std::string::npos ||
                            problem.find("rename") != std::string::npos;
        const bool missing = !output && !std::filesystem::exists(e.source(), ec);
        PyErr_SetString(missing ? PyExc_FileNotFoundError : PyExc_OSError, e.what());
      } else {
        PyErr_SetString(PyExc_ValueError, e.what());
      }
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const CheckFailure& e) {
      PyErr_SetString(check_failure.ptr(), e.what());
    }
  });
}

}  // namespace osvp::python
