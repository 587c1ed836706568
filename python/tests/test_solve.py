"""solve(): known optima checked by hand, exact vs heuristic relations, errors, Ctrl-C, GIL."""

import itertools
import os
import signal
import threading
import time

import numpy as np
import pytest

import osvp
from conftest import random_instance, run_osvp


def brute_force_optimum(inst: osvp.Instance) -> float:
    """The optimum by enumerating every subset (independent of osvp's solvers and checker)."""
    n = inst.num_columns
    best = float("inf")
    rows = [set(inst.columns_of(i)) for i in range(inst.num_rows)]
    demand, cost = inst.demand, inst.cost
    for mask in range(1 << n):
        chosen = {j for j in range(n) if mask >> j & 1}
        if any(j not in chosen for j in inst.fixed_columns):
            continue
        if any(a in chosen and b in chosen for a, b in inst.conflicts):
            continue
        if all(len(rows[i] & chosen) >= demand[i] for i in range(inst.num_rows)):
            best = min(best, sum(cost[j] for j in chosen))
    return best


def test_textbook_optimum_and_greedy(textbook):
    # Costs 4 2 2 1; rows {0,1}, {0,1}, {0,2}, {0,2}, {1,3}, {2,3} (0-based). Columns 1 and 2
    # (cost 4) cover every row; no selection of cost 3 does (rows 0 and 2 need column 0 or both
    # 1 and 2). Greedy takes column 3 first (cost 1 for 2 rows), then pays 4 more: 5.
    exact = osvp.solve(textbook, solver="exact")
    assert (exact.status, exact.objective, exact.columns) == ("optimal", 4, [1, 2])
    assert exact.bound == 4 and exact.gap == 0
    greedy = osvp.solve(textbook, solver="greedy", presolve=False)
    assert greedy.status == "feasible" and greedy.objective == 5
    assert 3 in greedy.columns


def test_small_multicover_optimum(multicover):
    # Documented in the file: optimum 7 = views {0, 2, 3, 5}.
    for solver in ("exact", "cbc"):
        s = osvp.solve(multicover, solver=solver, time_limit=30)
        assert (s.status, s.objective, s.columns) == ("optimal", 7, [0, 2, 3, 5]), solver
        assert osvp.check_selection(multicover, s.columns) is None
    assert brute_force_optimum(multicover) == 7


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_exact_against_heuristics_and_enumeration(seed):
    inst = random_instance(seed, rows=25, columns=12, density=0.2)
    exact = osvp.solve(inst, solver="exact", seed=seed)
    assert exact.status == "optimal"
    assert exact.objective == brute_force_optimum(inst)
    assert exact.bound == exact.objective
    for solver in ("greedy", "local-search"):
        h = osvp.solve(inst, solver=solver, seed=seed, time_limit=2, move_budget=2000
                       if solver == "local-search" else -1)
        assert h.has_solution and h.objective >= exact.objective, solver
        assert h.bound <= exact.objective + 1e-9
        assert osvp.check_selection(inst, h.columns) is None
    lp = osvp.solve(inst, solver="lp-ipopt", time_limit=30)
    assert lp.bound <= exact.objective + 1e-6


def test_formulation_options_apply(multicover):
    opts = osvp.FormulationOptions(alpha=1, start_view=3)
    f = osvp.formulate(multicover, opts)
    assert f.model.demand.tolist() == [1] * 8
    assert f.start_view == 3 and 3 in f.model.fixed_columns
    s = osvp.solve(multicover, solver="exact", formulation=opts)
    assert s.status == "optimal"
    assert 3 in s.columns and 0 in s.columns  # the file's fixed column stays
    assert s.objective == brute_force_optimum(f.model)
    # beta needs view positions: pairs closer than beta exclude each other.
    ring = osvp.formulate(multicover, osvp.FormulationOptions(beta=3.5)).model
    assert len(ring.conflicts) > len(multicover.conflicts)


def test_solution_fields_and_determinism(multicover):
    a = osvp.solve(multicover, solver="local-search", seed=7, move_budget=500)
    b = osvp.solve(multicover, solver="local-search", seed=7, move_budget=500)
    assert a.columns == b.columns and a.objective == b.objective
    assert a.seed == 7 and a.solver == "local-search"
    assert isinstance(a.statistics, dict) and all(isinstance(v, float) for v in a.statistics.values())
    assert isinstance(a.options, dict)
    assert a.presolve is not None
    assert osvp.solve(multicover, presolve=False).presolve is None


def test_infeasible_is_proved(multicover):
    # Every row demands 3 but views 1-2 and 4-5 conflict: the brute force finds nothing.
    opts = osvp.FormulationOptions(alpha=3)
    model = osvp.formulate(multicover, opts).model
    assert brute_force_optimum(model) == float("inf")
    s = osvp.solve(multicover, solver="exact", formulation=opts)
    assert s.status == "infeasible" and not s.has_solution and s.columns == []
    assert s.objective == float("inf")


def test_errors_are_value_errors_with_the_cli_messages(multicover, tmp_path):
    with pytest.raises(ValueError, match=r"^unknown solver 'simplex' \(known: "):
        osvp.solve(multicover, solver="simplex")
    with pytest.raises(ValueError, match="time_limit must be positive"):
        osvp.solve(multicover, time_limit=0)
    with pytest.raises(ValueError, match="row_filter 'some' is not one of none, paper, stated"):
        osvp.FormulationOptions(row_filter="some")
    with pytest.raises(ValueError, match="alpha must be at least 1"):
        osvp.formulate(multicover, osvp.FormulationOptions(alpha=0))
    with pytest.raises(ValueError) as error:
        osvp.solve(multicover, solver="simplex")
    path = tmp_path / "m.osvp"
    osvp.write_instance(multicover, str(path))
    cli = run_osvp("solve", str(path), "--solver", "simplex")
    assert cli.stderr == f"osvp: error: {error.value}\n"


def long_instance() -> osvp.Instance:
    return random_instance(11, rows=400, columns=150, density=0.04)


def test_ctrl_c_raises_keyboard_interrupt_promptly():
    inst = long_instance()
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        osvp.solve(inst, solver="local-search", time_limit=30)  # runs to its limit otherwise
    elapsed = time.monotonic() - start
    timer.join()
    assert 0.3 <= elapsed < 5
    # Python's own handler is back, and the next solve is not interrupted.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    assert osvp.solve(inst, solver="greedy").has_solution


def test_the_gil_is_released_during_a_solve():
    # (The Ctrl-C test shows it too: its timer thread is Python code that must run mid-solve.)
    inst = long_instance()
    result = {}
    worker = threading.Thread(
        target=lambda: result.setdefault("s", osvp.solve(inst, solver="local-search", time_limit=0.8)))
    worker.start()
    ticks = 0
    while worker.is_alive():  # with the GIL held by the solve, this loop would stall until its end
        time.sleep(0.01)
        ticks += 1
    worker.join()
    assert ticks >= 10
    assert result["s"].has_solution


def test_solvers_listed():
    names = {s["name"]: s["exact"] for s in osvp.solvers()}
    assert names["exact"] and names["cbc"] and not names["greedy"]
