// The Python module osvp._core: one registration function per part of the library.
//
// Every call that runs the pipeline (read, formulate, solve, plan, study) goes through
// run_interruptible (interrupt.hpp): the GIL is released while osvp works and Ctrl-C becomes
// KeyboardInterrupt. osvp's errors become Python's (errors.hpp) with the command line's one-line
// messages.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace osvp::python {

namespace py = pybind11;

void register_errors(py::module_& m);
void register_instances(py::module_& m);
void register_solve(py::module_& m);
void register_plan(py::module_& m);
void register_study(py::module_& m);

// Python -> JSON through the json module (NaN and infinity refused, as JSON has neither).
nlohmann::json python_to_json(const py::handle& object);

}  // namespace osvp::python
