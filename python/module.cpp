#include <pybind11/pybind11.h>

#include "instances/base/version.hpp"
#include "python/bindings.hpp"

namespace osvp::python {

nlohmann::json python_to_json(const py::handle& object) {
  const std::string text = py::module_::import("json")
                               .attr("dumps")(object, py::arg("allow_nan") = false)
                               .cast<std::string>();
  return nlohmann::json::parse(text);
}

}  // namespace osvp::python

PYBIND11_MODULE(_core, m) {
  using namespace osvp::python;
  m.doc() =
      "osvp: one-shot view planning and a set-covering solver testbed (the C++ core; import "
      "osvp, not osvp._core).";
  m.attr("__version__") = osvp::osvp_version();
  m.attr("git_commit") = osvp::osvp_git_commit();
  register_errors(m);
  register_instances(m);
  register_solve(m);
  register_plan(m);
  register_study(m);
}
