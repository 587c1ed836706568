"""Type stubs of osvp._core, the C++ core of the osvp package (pybind11)."""

from typing import Any, Optional, Sequence

import numpy as np
import numpy.typing as npt

__version__: str
git_commit: str

class CheckFailure(RuntimeError):
    """The independent checker rejected a back end's result: a bug in osvp."""

class Instance:
    """A set-covering instance: min cost @ x, A x >= demand, fixed columns, conflict pairs."""

    @property
    def name(self) -> str: ...
    @property
    def num_rows(self) -> int: ...
    @property
    def num_columns(self) -> int: ...
    @property
    def num_nonzeros(self) -> int: ...
    @property
    def cost(self) -> npt.NDArray[np.float64]: ...
    @property
    def demand(self) -> npt.NDArray[np.int32]: ...
    @property
    def fixed_columns(self) -> list[int]: ...
    @property
    def conflicts(self) -> list[tuple[int, int]]: ...
    @property
    def view_positions(self) -> npt.NDArray[np.float64]: ...
    @property
    def element_positions(self) -> npt.NDArray[np.float64]: ...
    @property
    def provenance(self) -> list[tuple[str, str]]: ...
    def columns_of(self, row: int) -> list[int]: ...
    def rows_of(self, column: int) -> list[int]: ...
    def coverage_csr(
        self,
    ) -> tuple[
        npt.NDArray[np.float64], npt.NDArray[np.int32], npt.NDArray[np.int64], tuple[int, int]
    ]:
        """(data, indices, indptr, shape) for scipy.sparse.csr_matrix."""
    @staticmethod
    def from_csr(
        data: npt.ArrayLike,
        indices: npt.ArrayLike,
        indptr: npt.ArrayLike,
        shape: tuple[int, int],
        *,
        cost: Optional[npt.ArrayLike] = None,
        demand: Optional[npt.ArrayLike] = None,
        name: str = "instance",
        fixed_columns: Sequence[int] = (),
        conflicts: Sequence[tuple[int, int]] = (),
        view_positions: Optional[npt.ArrayLike] = None,
    ) -> Instance: ...
    def __eq__(self, other: object) -> bool: ...

class FormulationOptions:
    alpha: Optional[int]
    row_filter: str  # "none", "paper", "stated"
    filter_threshold: int
    start_view: Optional[int]
    initial_position: Optional[npt.NDArray[np.float64]]
    beta: float
    def __init__(
        self,
        *,
        alpha: Optional[int] = None,
        row_filter: str = "none",
        filter_threshold: int = 20,
        start_view: Optional[int] = None,
        initial_position: Optional[Sequence[float]] = None,
        beta: float = 0.0,
    ) -> None: ...

class FormulatedModel:
    @property
    def model(self) -> Instance: ...
    @property
    def kept_rows(self) -> list[int]: ...
    @property
    def start_view(self) -> Optional[int]: ...

class Solution:
    """A verified result: status "optimal" / "infeasible" only when proved."""

    @property
    def status(self) -> str: ...  # "optimal", "feasible", "infeasible", "unknown"
    @property
    def objective(self) -> float: ...  # inf without a selection
    @property
    def bound(self) -> float: ...  # proved lower bound on the optimum
    @property
    def gap(self) -> float: ...
    @property
    def columns(self) -> list[int]: ...
    @property
    def has_solution(self) -> bool: ...
    @property
    def solver(self) -> str: ...
    @property
    def seconds(self) -> float: ...
    @property
    def seed(self) -> int: ...
    @property
    def message(self) -> str: ...
    @property
    def statistics(self) -> dict[str, float]: ...
    @property
    def options(self) -> dict[str, str]: ...
    @property
    def presolve(self) -> Optional[str]: ...

def read_instance(path: str, format: Optional[str] = None) -> Instance: ...
def write_instance(instance: Instance, path: str, format: Optional[str] = None) -> None: ...
def instance_formats() -> list[str]: ...
def formulate(instance: Instance, options: FormulationOptions) -> FormulatedModel: ...
def solve(
    instance: Instance,
    *,
    solver: str = "greedy",
    time_limit: float = 60.0,
    seed: int = 1,
    formulation: Optional[FormulationOptions] = None,
    presolve: bool = True,
    move_budget: int = -1,
    threads: int = 1,
) -> Solution: ...
def solvers() -> list[dict[str, Any]]: ...
def check_selection(instance: Instance, columns: Sequence[int]) -> Optional[str]: ...
def plan(mesh: str = "builtin:default", *, out: Optional[str] = None, **options: Any) -> dict[str, Any]:
    """`osvp plan` with the flags as keywords; returns plan.json as a dict."""
def read_study_csv(path: str) -> list[dict[str, Any]]: ...
def study(spec: dict[str, Any], *, jobs: int = 1) -> list[dict[str, Any]]: ...
