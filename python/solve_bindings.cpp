// Formulation options, formulate(), solve() and the independent checker.
//
// solve() is `osvp solve`: formulate (when options are given), presolve (unless told not to),
// run the back end with the GIL released, and check the result with the independent checker on
// the model that was asked about (analysis/verification/checked_solve.hpp). A rejected result
// raises osvp.CheckFailure; the returned Solution is always a verified one.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>

#include "analysis/verification/checked_solve.hpp"
#include "analysis/verification/checker.hpp"
#include "formulations/formulation.hpp"
#include "instances/base/error.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"
#include "solvers/backend.hpp"

namespace osvp::python {
namespace {

// What solve() returns: the back end's verified claims.
struct PySolution {
  Solution solution;
  std::optional<std::string> presolve;  // the reductions' summary, when presolve ran
};

RowFilter row_filter_argument(const std::string& name) {
  if (auto f = row_filter_from_name(name)) return *f;
  throw InputError("row_filter '" + name + "' is not one of none, paper, stated");
}

FormulationOptions make_formulation(std::optional<std::int32_t> alpha,
                                    const std::string& row_filter, std::int32_t filter_threshold,
                                    std::optional<std::int32_t> start_view,
                                    std::optional<Eigen::Vector3d> initial_position, double beta) {
  FormulationOptions o;
  o.alpha = alpha;
  o.row_filter = row_filter_argument(row_filter);
  o.filter_threshold = filter_threshold;
  if (start_view) o.start_view = ColumnIndex(*start_view);
  o.initial_position = initial_position;
  o.beta = beta;
  return o;
}

PySolution solve(const Instance& instance, const std::string& solver, double time_limit,
                 std::uint64_t seed, const std::optional<FormulationOptions>& formulation,
                 bool presolve, std::int64_t move_budget, int threads) {
  if (!(time_limit > 0)) throw InputError("time_limit must be positive");
  if (move_budget != -1 && move_budget < 1) throw InputError("move_budget must be at least 1");
  if (move_budget != -1 && solver != "local-search")
    throw InputError("move_budget applies to solver local-search only, not '" + solver + "'");
  if (threads < 1) throw InputError("threads must be at least 1");
  auto backend = make_backend(solver);
  return run_interruptible([&](const std::atomic<bool>* interrupt) {
    const Instance model = formulation ? formulate(instance, *formulation).model : instance;
    SolverOptions options;
    options.time_limit_seconds = time_limit;
    options.seed = seed;
    options.move_budget = move_budget;
    options.threads = threads;
    options.interrupt = interrupt;
    PresolvedSolve result = solve_with_presolve_checked(*backend, model, options, presolve);
    PySolution s{std::move(result.solution), std::nullopt};
    if (result.presolve)
      s.presolve = result.presolve->infeasible ? "infeasible: " + result.presolve->reason
                                               : result.presolve->reductions.summary();
    return s;
  });
}

py::dict pairs_to_dict(const std::vector<std::pair<std::string, std::string>>& pairs) {
  py::dict d;
  for (const auto& [k, v] : pairs) d[py::str(k)] = v;
  return d;
}

void register_formulation(py::module_& m) {
  py::class_<FormulationOptions>(m, "FormulationOptions", R"doc(
How a raw instance becomes the solved model (formulations/formulation.hpp): every kept row
demands `alpha` (None: the file's demands), rows are filtered by `row_filter` ("none", "paper":
keep rows seen by more than `filter_threshold` columns, "stated": drop rows seen by fewer than
alpha), `start_view` (a column) or `initial_position` (its nearest candidate) is fixed to 1, and
pairs of views closer than `beta` exclude each other (needs view positions).)doc")
      .def(py::init(&make_formulation), py::kw_only(), py::arg("alpha") = py::none(),
           py::arg("row_filter") = "none", py::arg("filter_threshold") = 20,
           py::arg("start_view") = py::none(), py::arg("initial_position") = py::none(),
           py::arg("beta") = 0.0)
      .def_readwrite("alpha", &FormulationOptions::alpha)
      .def_property(
          "row_filter", [](const FormulationOptions& o) { return row_filter_name(o.row_filter); },
          [](FormulationOptions& o, const std::string& s) {
            o.row_filter = row_filter_argument(s);
          })
      .def_readwrite("filter_threshold", &FormulationOptions::filter_threshold)
      .def_property(
          "start_view",
          [](const FormulationOptions& o) -> std::optional<std::int32_t> {
            if (!o.start_view) return std::nullopt;
            return o.start_view->value();
          },
          [](FormulationOptions& o, std::optional<std::int32_t> v) {
            o.start_view = v ? std::optional<ColumnIndex>(ColumnIndex(*v)) : std::nullopt;
          })
      .def_readwrite("initial_position", &FormulationOptions::initial_position)
      .def_readwrite("beta", &FormulationOptions::beta)
      .def("__repr__", [](const FormulationOptions& o) {
        return "FormulationOptions(alpha=" + (o.alpha ? std::to_string(*o.alpha) : "None") +
               ", row_filter='" + row_filter_name(o.row_filter) +
               "', beta=" + std::to_string(o.beta) + ")";
      });

  py::class_<FormulatedModel>(m, "FormulatedModel", "The model formulate() derived.")
      .def_readonly("model", &FormulatedModel::model, "The model the back ends solve.")
      .def_property_readonly(
          "kept_rows",
          [](const FormulatedModel& f) {
            std::vector<std::int32_t> v;
            for (RowIndex r : f.kept_rows) v.push_back(r.value());
            return v;
          },
          "Model row k came from raw row kept_rows[k].")
      .def_property_readonly("start_view",
                             [](const FormulatedModel& f) -> std::optional<std::int32_t> {
                               if (!f.start_view) return std::nullopt;
                               return f.start_view->value();
                             });

  m.def(
      "formulate",
      [](const Instance& raw, const FormulationOptions& options) {
        return run_interruptible([&](const std::atomic<bool>*) { return formulate(raw, options); });
      },
      py::arg("instance"), py::arg("options"),
      "Derives the model to solve from a raw instance; ValueError for options that do not apply.");
}

void register_solution(py::module_& m) {
  py::class_<PySolution>(m, "Solution", R"doc(
A verified result of solve(). `status` is "optimal" or "infeasible" only when proved, "feasible"
for a selection without a proof, "unknown" without a selection. `objective` is inf without a
selection; `bound` is a proved lower bound on the optimum.)doc")
      .def_property_readonly("status",
                             [](const PySolution& s) { return status_name(s.solution.status); })
      .def_property_readonly("objective", [](const PySolution& s) { return s.solution.objective; })
      .def_property_readonly("bound", [](const PySolution& s) { return s.solution.lower_bound; })
      .def_property_readonly(
          "gap", [](const PySolution& s) { return s.solution.gap(); },
          "(objective - bound) / objective; 0 when optimal, inf without one.")
      .def_property_readonly(
          "columns",
          [](const PySolution& s) {
            std::vector<std::int32_t> v;
            for (ColumnIndex c : s.solution.columns) v.push_back(c.value());
            return v;
          },
          "The selected columns, ascending.")
      .def_property_readonly("has_solution",
                             [](const PySolution& s) { return has_solution(s.solution.status); })
      .def_property_readonly("solver", [](const PySolution& s) { return s.solution.backend; })
      .def_property_readonly("seconds", [](const PySolution& s) { return s.solution.seconds; })
      .def_property_readonly("seed", [](const PySolution& s) { return s.solution.seed; })
      .def_property_readonly(
          "message", [](const PySolution& s) { return s.solution.message; },
          "Why: the infeasibility reason, \"time limit\", ...")
      .def_property_readonly(
          "statistics",
          [](const PySolution& s) {
            py::dict d;
            for (const auto& [k, v] : s.solution.statistics) d[py::str(k)] = v;
            return d;
          },
          "Back-end statistics (nodes, moves, iterations, ...) by name.")
      .def_property_readonly(
          "options", [](const PySolution& s) { return pairs_to_dict(s.solution.options); },
          "The options the back end used.")
      .def_property_readonly(
          "presolve", [](const PySolution& s) { return s.presolve; },
          "What presolve removed (None when it did not run).")
      .def("__repr__", [](const PySolution& s) {
        return "<osvp.Solution " + status_name(s.solution.status) + " objective " +
               std::to_string(s.solution.objective) + " (" + s.solution.backend + ")>";
      });
}

}  // namespace

void register_solve(py::module_& m) {
  register_formulation(m);
  register_solution(m);
  m.def("solve", &solve, py::arg("instance"), py::kw_only(), py::arg("solver") = "greedy",
        py::arg("time_limit") = 60.0, py::arg("seed") = 1, py::arg("formulation") = py::none(),
        py::arg("presolve") = true, py::arg("move_budget") = -1, py::arg("threads") = 1,
        R"doc(
Solves `instance` (formulated first when `formulation` is given) with one back end, as
`osvp solve`: presolve unless presolve=False, the time limit in seconds, the seed. The GIL is
released while it runs; Ctrl-C raises KeyboardInterrupt. The result passed the independent
checker; ValueError for an unknown solver or bad options.)doc");
  m.def(
      "solvers",
      [] {
        py::list l;
        for (const auto& b : available_backends())
          l.append(py::dict(py::arg("name") = b.name, py::arg("description") = b.description,
                            py::arg("exact") = b.exact));
        return l;
      },
      "The back ends: name, description and whether they prove optimality.");
  m.def(
      "check_selection",
      [](const Instance& instance,
         const std::vector<std::int32_t>& columns) -> std::optional<std::string> {
        std::vector<ColumnIndex> c;
        for (std::int32_t j : columns) c.emplace_back(j);
        const Verdict v = check_selection(instance, c);
        if (v.ok) return std::nullopt;
        return v.problem;
      },
      py::arg("instance"), py::arg("columns"),
      "The independent checker: None when the selection is feasible, else its first violation.");
}

}  // namespace osvp::python
