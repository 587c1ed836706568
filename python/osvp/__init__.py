"""osvp: one-shot view planning from a prior mesh, and a set-covering solver testbed.

The C++ library as a Python module (pybind11). Instances in every format, the coverage matrix
as scipy CSR arrays, formulations, every back end (results verified by the independent
checker), `osvp plan` and studies as rows for pandas. See docs/python.md.

    import osvp
    inst = osvp.read_instance("scp41.txt")
    sol = osvp.solve(inst, solver="exact", time_limit=10)
    print(sol.status, sol.objective, sol.bound)
"""

from ._core import (
    CheckFailure,
    FormulatedModel,
    FormulationOptions,
    Instance,
    Solution,
    __version__,
    check_selection,
    formulate,
    git_commit,
    instance_formats,
    plan,
    read_instance,
    read_study_csv,
    solve,
    solvers,
    study,
    write_instance,
)

__all__ = [
    "CheckFailure",
    "FormulatedModel",
    "FormulationOptions",
    "Instance",
    "Solution",
    "__version__",
    "check_selection",
    "formulate",
    "git_commit",
    "instance_formats",
    "plan",
    "read_instance",
    "read_study_csv",
    "solve",
    "solvers",
    "study",
    "write_instance",
]
