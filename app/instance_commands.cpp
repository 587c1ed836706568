// `osvp solve`, `osvp export`, `osvp convert`, `osvp verify`: the set-covering side of the
// command line. `solve` and `export` formulate the input (app/formulation_flags.hpp) and, unless
// told otherwise, presolve it; what `solve` reports and checks always refers to the formulated
// model, never to the presolved one.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "analysis/plan/beta_search.hpp"
#include "analysis/verification/checked_solve.hpp"
#include "analysis/verification/checker.hpp"
#include "analysis/verification/solution_file.hpp"
#include "app/command_context.hpp"
#include "app/common_options.hpp"
#include "app/exit_codes.hpp"
#include "app/formulation_flags.hpp"
#include "formulations/formulation.hpp"
#include "formulations/presolve.hpp"
#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/backend.hpp"

namespace osvp {
namespace {

std::optional<InstanceFormat> format_flag(const std::string& name, const std::string& flag) {
  if (name.empty() || name == "auto") return std::nullopt;
  auto f = value_of(kInstanceFormatNames, name);
  if (!f)
    throw InputError(flag + " '" + name + "' is not a format (auto, " +
                     joined_names(kInstanceFormatNames) + ")");
  return f;
}

std::string backend_help() {
  std::string s = "back end:";
  for (const auto& b : available_backends()) s += "\n  " + b.name + ": " + b.description;
  return s;
}

std::string fmt_number(double v) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : "-inf";
  return format_double(v);
}

void print_presolve_line(const std::optional<PresolveResult>& presolve, std::ostream& out) {
  out << "presolve   ";
  if (!presolve) {
    out << "off\n";
    return;
  }
  if (presolve->infeasible) {
    out << "infeasible";
  } else {
    out << presolve->reduced.num_rows() << " rows, " << presolve->reduced.num_columns()
        << " columns left; " << presolve->reductions.summary();
  }
  out << " (" << format_fixed(presolve->seconds, 3) << " s)\n";
}

void print_solution_summary(const Instance& model, const Solution& s,
                            const std::optional<PresolveResult>& presolve, std::ostream& out) {
  out << "instance   " << model.name << " (" << model.num_rows() << " rows, " << model.num_columns()
      << " columns, " << model.matrix.num_nonzeros() << " nonzeros";
  if (!model.conflicts.empty()) out << ", " << model.conflicts.size() << " conflicts";
  if (!model.fixed_columns.empty()) out << ", " << model.fixed_columns.size() << " fixed";
  out << ")\n";
  print_presolve_line(presolve, out);
  out << "solver     " << s.backend << "\n";
  out << "status     " << status_name(s.status) << (s.message.empty() ? "" : " (" + s.message + ")")
      << "\n";
  if (has_solution(s.status)) {
    out << "objective  " << fmt_number(s.objective) << "\n";
    out << "bound      " << fmt_number(s.lower_bound) << "\n";
    out << "gap        " << format_fixed(100.0 * s.gap(), 2) << " %\n";
    out << "columns    " << s.columns.size() << ":";
    for (ColumnIndex c : s.columns) out << ' ' << c.value();
    out << "\n";
  }
  out << "time       " << format_fixed(s.seconds, 3) << " s\n";
  out << "checker    ok\n";
}

int exit_code_for(const Solution& s) {
  switch (s.status) {
    case SolveStatus::kOptimal:
    case SolveStatus::kFeasible:
      return exit_code::kSuccess;
    case SolveStatus::kInfeasible:
      return exit_code::kInfeasible;
    case SolveStatus::kUnknown:
      return exit_code::kNoSolution;
  }
  return exit_code::kInternalError;
}

// A failing solve says why on stderr in one line, whatever stdout holds (summary or JSON).
void report_no_solution(const std::string& instance, const Solution& s) {
  if (has_solution(s.status)) return;
  std::cerr << "osvp: solve: " << instance << ": " << status_name(s.status)
            << (s.message.empty() ? "" : " (" + s.message + ")") << "\n";
}

// The output file and the --from/--to formats, shared by export and convert.
void add_output_format_options(CLI::App& cmd, std::string& out, std::string& from,
                               std::string& to) {
  cmd.add_option("output", out, "output file: .osvp, .txt (OR-Library rows), .mps, .lp, .mtx")
      ->required();
  cmd.add_option("--from", from, "input format (auto, native, orlib, rail, steiner, mtx)")
      ->capture_default_str();
  cmd.add_option("--to", to, "output format (auto, native, orlib, mps, lp, mtx)")
      ->capture_default_str();
}

}  // namespace

template <class Args>
void run_beta_search(const Args& args, CommandContext& context) {
  BetaSearchOptions search;
  const std::optional<BetaSearchMode> mode = value_of(kBetaSearchModeNames, args.beta_search);
  if (!mode)
    throw InputError("--beta-search '" + args.beta_search + "' is not one of none, " +
                     joined_names(kBetaSearchModeNames));
  search.mode = *mode;
  if (args.formulation.beta != 0) throw InputError("--beta and --beta-search exclude each other");
  if (!(args.search_time_limit > 0)) throw InputError("--search-time-limit must be positive");
  search.presolve = !args.no_presolve;
  search.total_time_limit_seconds = args.search_time_limit;
  const FormulationOptions formulation = formulation_options(args.formulation);
  auto backend = make_backend(args.solver);
  const Instance raw = read_instance(args.instance, format_flag(args.format, "--format"));
  SolverOptions options;
  options.time_limit_seconds = args.time_limit;
  options.seed = args.seed;
  options.move_budget = args.move_budget;
  options.verbosity = args.verbosity;
  options.interrupt = &context.interrupted;
  const BetaSearchResult result = search_beta(raw, formulation, *backend, options, search);
  throw_if_interrupted(context);
  nlohmann::ordered_json json = result.found ? solution_to_json(result.model.model, result.solution)
                                             : nlohmann::ordered_json::object();
  json["beta_search"] = beta_search_to_json(result, search.mode);
  if (!args.out.empty()) write_file_atomically(args.out, json.dump(2) + "\n");
  if (args.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "beta search (" << beta_search_mode_name(search.mode) << ", " << backend->name()
              << ")\n";
    std::cout << "  beta      conflicts  status      views  bound       seconds\n";
    for (const auto& p : result.probes) {
      char line[160];
      std::snprintf(line, sizeof line, "  %-9.6g %9lld  %-10s %6d  %-10.6g %8.3f\n", p.beta,
                    static_cast<long long>(p.conflicts), status_name(p.status).c_str(), p.views,
                    p.lower_bound, p.seconds);
      std::cout << line;
    }
    if (result.found) {
      std::cout << "largest feasible beta " << format_double(result.beta) << " (next candidate "
                << fmt_number(result.next_candidate)
                << (result.decided ? ", proved" : ", not proved") << ")\n";
      print_solution_summary(result.model.model, result.solution, std::nullopt, std::cout);
    } else {
      std::cout << "no feasible beta found\n";
    }
    if (!result.note.empty()) std::cout << "note       " << result.note << "\n";
    std::cout << "time       " << format_fixed(result.seconds, 3) << " s in all\n";
  }
  context.exit_code = result.found ? exit_code_for(result.solution)
                                   : (result.decided && !result.heuristic ? exit_code::kInfeasible
                                                                          : exit_code::kNoSolution);
  if (!result.found)
    std::cerr << "osvp: solve: " << args.instance << ": no feasible beta found"
              << (result.note.empty() ? "" : " (" + result.note + ")") << "\n";
}

void add_solve_command(CLI::App& app, CommandContext& context) {
  struct Args {
    std::string instance, format = "auto", solver = "greedy", out;
    double time_limit = 60;
    std::uint64_t seed = 1;
    std::int64_t move_budget = -1;
    bool json = false, no_presolve = false;
    int verbosity = 0, threads = 1;
    std::string beta_search = "none";
    double search_time_limit = std::numeric_limits<double>::infinity();
    FormulationFlags formulation;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("solve", "solve a set-covering instance with one back end");
  cmd->add_option("instance", args->instance,
                  "instance file (.osvp, OR-Library, rail, Steiner, .mtx)")
      ->required();
  cmd->add_option("--format", args->format, "input format: auto, native, orlib, rail, steiner, mtx")
      ->capture_default_str();
  cmd->add_option("--solver", args->solver, backend_help())->capture_default_str();
  cmd->add_option("--time-limit", args->time_limit, "wall-clock limit in seconds")
      ->capture_default_str();
  add_seed_option(*cmd, args->seed, "random seed (same seed, same result)");
  cmd->add_option("--move-budget", args->move_budget,
                  "local-search: stop after this many moves (with a seed, the same bits on "
                  "every machine; --time-limit still applies)");
  cmd->add_option("--threads", args->threads,
                  "exact: threads of the search (2 or more split it into regions; the result "
                  "is the same for any count above 1)")
      ->check(CLI::Range(1, kMaxThreads))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "write the solution as JSON to this file");
  cmd->add_flag("--json", args->json, "print the solution as JSON instead of the summary");
  cmd->add_flag("-v,--verbose", args->verbosity, "progress on stderr (repeat for more)");
  cmd->add_flag("--no-presolve", args->no_presolve, "solve the formulated model as it is");
  cmd->add_option(
         "--beta-search", args->beta_search,
         "search the largest feasible beta: none, grid (paper: 0, 1.0, 1.1, ..., 9.9) or exact "
         "(breakpoints of the conflict set); --time-limit applies per probe")
      ->capture_default_str();
  cmd->add_option("--search-time-limit", args->search_time_limit,
                  "total limit of the beta search in seconds");
  add_formulation_flags(*cmd, args->formulation);
  cmd->callback([args, &context] {
    context.run = [args, &context] {
      if (!(args->time_limit > 0)) throw InputError("--time-limit must be positive");
      check_move_budget_flag(args->move_budget, args->solver);
      refuse_output_naming_input(args->out, {args->instance});
      if (args->beta_search != "none") {
        run_beta_search(*args, context);
        return;
      }
      const FormulationOptions formulation = formulation_options(args->formulation);
      auto backend = make_backend(args->solver);
      const Instance raw = read_instance(args->instance, format_flag(args->format, "--format"));
      const Instance model = formulate(raw, formulation).model;
      SolverOptions options;
      options.time_limit_seconds = args->time_limit;
      options.seed = args->seed;
      options.move_budget = args->move_budget;
      options.threads = args->threads;
      options.verbosity = args->verbosity;
      options.interrupt = &context.interrupted;
      const PresolvedSolve result =
          solve_with_presolve_checked(*backend, model, options, !args->no_presolve);
      const Solution& solution = result.solution;
      throw_if_interrupted(context);
      if (!args->out.empty()) write_solution_file(args->out, model, solution);
      if (args->json) {
        std::cout << solution_to_json(model, solution).dump(2) << "\n";
      } else {
        print_solution_summary(model, solution, result.presolve, std::cout);
      }
      context.exit_code = exit_code_for(solution);
      report_no_solution(args->instance, solution);
    };
  });
}

void add_export_command(CLI::App& app, CommandContext& context) {
  struct Args {
    std::string in, out, from = "auto", to = "auto";
    bool presolved = false;
    FormulationFlags formulation;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "export", "write the formulated model (before or after presolve) as native, MPS or LP");
  cmd->add_option("instance", args->in, "raw instance")->required();
  add_output_format_options(*cmd, args->out, args->from, args->to);
  cmd->add_flag("--presolved", args->presolved,
                "write the presolved model (forced columns removed; their cost is the objective "
                "offset, recorded in "
                "the native file's provenance)");
  add_formulation_flags(*cmd, args->formulation);
  cmd->callback([args, &context] {
    context.run = [args, &context] {
      refuse_output_naming_input(args->out, {args->in});
      const FormulationOptions formulation = formulation_options(args->formulation);
      const auto to = format_flag(args->to, "--to");
      const Instance raw = read_instance(args->in, format_flag(args->from, "--from"));
      const Instance model = formulate(raw, formulation).model;
      std::optional<PresolveResult> reduced;
      if (args->presolved) {
        reduced = presolve(model);
        if (reduced->infeasible) {
          std::cerr << "osvp: export: " << reduced->reason << "; nothing written\n";
          context.exit_code = exit_code::kInfeasible;
          return;
        }
      }
      const Instance& written = reduced ? reduced->reduced : model;
      throw_if_interrupted(context);
      write_instance(written, args->out, to);
      std::cout << "wrote " << args->out << " (" << written.num_rows() << " rows, "
                << written.num_columns() << " columns, " << written.matrix.num_nonzeros()
                << " nonzeros, " << written.conflicts.size() << " conflicts, "
                << written.fixed_columns.size() << " fixed)\n";
      if (reduced) {
        std::cout << "presolve: " << reduced->reductions.summary() << "\n";
        std::cout << "objective offset " << fmt_number(reduced->objective_offset) << " ("
                  << reduced->forced_in.size()
                  << " forced columns, not part of the written objective)\n";
      }
    };
  });
}

void add_convert_command(CLI::App& app, CommandContext& context) {
  struct Args {
    std::string in, out, from = "auto", to = "auto";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("convert", "convert an instance between formats (by extension or flag)");
  cmd->add_option("input", args->in, "input instance")->required();
  add_output_format_options(*cmd, args->out, args->from, args->to);
  cmd->callback([args, &context] {
    context.run = [args, &context] {
      refuse_output_naming_input(args->out, {args->in});
      const Instance instance = read_instance(args->in, format_flag(args->from, "--from"));
      throw_if_interrupted(context);
      write_instance(instance, args->out, format_flag(args->to, "--to"));
      std::cout << "wrote " << args->out << " (" << instance.num_rows() << " rows, "
                << instance.num_columns() << " columns, " << instance.matrix.num_nonzeros()
                << " nonzeros)\n";
    };
  });
}

// An "infeasible" claim lists nothing the checker can test, so osvp proves it itself: presolve's
// proof or the exact back end's. A solution found on the way refutes the claim; neither within
// the time limit leaves it unverified, which is not "ok".
Verdict verify_infeasible_claim(const Instance& instance, double time_limit,
                                CommandContext& context) {
  auto exact = make_backend("exact");
  SolverOptions options;
  options.time_limit_seconds = time_limit;
  options.interrupt = &context.interrupted;
  options.stop_at_first_solution = true;
  const Solution s = solve_with_presolve_checked(*exact, instance, options, true).solution;
  throw_if_interrupted(context);
  Verdict v;
  if (s.status == SolveStatus::kInfeasible) return v;
  v.ok = false;
  if (has_solution(s.status)) {
    v.problem = "claims 'infeasible', but the instance has a feasible selection of " +
                std::to_string(s.columns.size()) + " columns (cost " + fmt_number(s.objective) +
                ", found by the exact back end)";
  } else {
    v.problem =
        "the claim 'infeasible' is unverifiable: the exact back end neither proved it nor "
        "found a solution within " +
        fmt_number(time_limit) + " s (raise --time-limit)";
  }
  return v;
}

void add_verify_command(CLI::App& app, CommandContext& context) {
  struct Args {
    std::string instance, solution, format = "auto";
    double time_limit = 60;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "check a solution file against an instance (independent checker)");
  cmd->add_option("instance", args->instance, "instance file")->required();
  cmd->add_option("solution", args->solution, "solution JSON written by osvp solve --out")
      ->required();
  cmd->add_option("--format", args->format, "instance format")->capture_default_str();
  cmd->add_option("--time-limit", args->time_limit,
                  "seconds to prove an 'infeasible' claim with the exact back end")
      ->capture_default_str();
  cmd->callback([args, &context] {
    context.run = [args, &context] {
      if (!(args->time_limit > 0)) throw InputError("--time-limit must be positive");
      const Instance instance =
          read_instance(args->instance, format_flag(args->format, "--format"));
      const Solution solution = read_solution_file(args->solution);
      Verdict verdict = check_solution(instance, solution);
      if (verdict.ok && solution.status == SolveStatus::kInfeasible)
        verdict = verify_infeasible_claim(instance, args->time_limit, context);
      if (verdict.ok) {
        std::cout << "ok: " << status_name(solution.status);
        if (has_solution(solution.status))
          std::cout << ", objective " << fmt_number(solution.objective) << ", "
                    << solution.columns.size() << " columns";
        if (solution.status == SolveStatus::kInfeasible) std::cout << " (proved by osvp)";
        std::cout << "\n";
        context.exit_code = exit_code::kSuccess;
      } else {
        std::cerr << "osvp: verify: " << args->solution << ": " << verdict.problem << "\n";
        context.exit_code = exit_code::kCheckFailed;
      }
    };
  });
}

}  // namespace osvp
