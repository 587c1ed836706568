"""Shared helpers of the Python tests: the repository's test data and the osvp binary."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import osvp

SOURCE_DIR = pathlib.Path(os.environ.get("OSVP_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DATA = SOURCE_DIR / "tests" / "data"


def osvp_binary() -> str:
    binary = os.environ.get("OSVP_BINARY")
    if not binary:
        pytest.fail("OSVP_BINARY is not set (ctest sets it)")
    return binary


def run_osvp(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([osvp_binary(), *args], capture_output=True, text=True, timeout=120)


def random_instance(seed: int, rows: int, columns: int, density: float) -> osvp.Instance:
    """A seeded random 0/1 instance in which every row has at least one column."""
    rng = np.random.default_rng(seed)
    dense = rng.random((rows, columns)) < density
    for i in range(rows):
        if not dense[i].any():
            dense[i, rng.integers(columns)] = True
    indptr = np.concatenate([[0], np.cumsum(dense.sum(axis=1))])
    indices = np.concatenate([np.flatnonzero(dense[i]) for i in range(rows)])
    cost = rng.integers(1, 6, size=columns).astype(float)
    return osvp.Instance.from_csr(
        np.ones(len(indices)), indices, indptr, (rows, columns), cost=cost, name=f"random{seed}"
    )


@pytest.fixture
def multicover() -> osvp.Instance:
    return osvp.read_instance(str(DATA / "small-multicover.osvp"))


@pytest.fixture
def textbook() -> osvp.Instance:
    return osvp.read_instance(str(DATA / "textbook-greedy.txt"))
