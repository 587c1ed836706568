"""Instances: every format round-trips, the CSR arrays are the instance's columns, bad input
raises with the command line's one-line message."""

import re

import numpy as np
import pytest

import osvp
from conftest import DATA, random_instance, run_osvp


def test_small_multicover_as_documented(multicover):
    # tests/data/small-multicover.osvp: 8 rows, 6 columns, demand 2, view 0 fixed, 1-2 and 4-5
    # conflict, costs 1 1 2 1 2 3.
    assert (multicover.num_rows, multicover.num_columns, multicover.num_nonzeros) == (8, 6, 24)
    assert multicover.cost.tolist() == [1, 1, 2, 1, 2, 3]
    assert multicover.demand.tolist() == [2] * 8
    assert multicover.fixed_columns == [0]
    assert multicover.conflicts == [(1, 2), (4, 5)]
    assert multicover.view_positions.shape == (6, 3)
    assert multicover.view_positions[3].tolist() == [-3, 0, 0]
    assert multicover.columns_of(2) == [1, 2, 3]
    assert multicover.rows_of(0) == [0, 1, 3, 6, 7]


def test_csr_arrays_are_the_columns_of_every_row(multicover):
    data, indices, indptr, shape = multicover.coverage_csr()
    assert shape == (8, 6)
    assert data.dtype == np.float64 and indices.dtype == np.int32 and indptr.dtype == np.int64
    assert (data == 1).all() and len(data) == len(indices) == indptr[-1] == 24
    for i in range(shape[0]):
        assert indices[indptr[i] : indptr[i + 1]].tolist() == multicover.columns_of(i)
    # The transpose view: column j's rows are where j appears.
    for j in range(shape[1]):
        rows = [i for i in range(shape[0]) if j in indices[indptr[i] : indptr[i + 1]]]
        assert rows == multicover.rows_of(j)


def test_csr_arrays_make_the_scipy_matrix(multicover):
    import scipy.sparse  # python3-scipy (scripts/setup-debian.sh)

    data, indices, indptr, shape = multicover.coverage_csr()
    a = scipy.sparse.csr_matrix((data, indices, indptr), shape=shape).toarray()
    expected = np.zeros(shape)
    for i in range(shape[0]):
        expected[i, multicover.columns_of(i)] = 1
    assert (a == expected).all()
    # And back: any scipy CSR matrix (here with unsorted indices after a transpose-transpose).
    m = scipy.sparse.csr_matrix(a).T.tocsc().T.tocsr()
    assert osvp.Instance.from_csr(m.data, m.indices, m.indptr, m.shape).coverage_csr()[1].tolist() \
        == indices.tolist()


def test_from_csr_rebuilds_the_instance(multicover):
    data, indices, indptr, shape = multicover.coverage_csr()
    rebuilt = osvp.Instance.from_csr(
        data, indices, indptr, shape,
        cost=multicover.cost, demand=multicover.demand, name=multicover.name,
        fixed_columns=multicover.fixed_columns, conflicts=multicover.conflicts,
    )
    assert rebuilt == multicover
    # scipy allows unsorted indices within a row: they are sorted.
    shuffled = indices.copy()
    shuffled[0:3] = shuffled[0:3][::-1]
    assert osvp.Instance.from_csr(data, shuffled, indptr, shape).columns_of(0) == [0, 1, 5]


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda d, i, p: (d * 2, i, p), "coverage entries must be 1"),
        (lambda d, i, p: (d, np.where(i == 5, 9, i), p), "column 9 is out of range [0, 6)"),
        (lambda d, i, p: (d, i, p[:-1]), "indptr has 8 entries, expected rows + 1 = 9"),
        (lambda d, i, p: (d[:-1], i, p), "data has 23 entries but indices has 24"),
    ],
)
def test_from_csr_refuses_bad_arrays(multicover, change, message):
    d, i, p = change(*multicover.coverage_csr()[:3])
    with pytest.raises(ValueError, match=re.escape(message)):
        osvp.Instance.from_csr(d, i, p, (8, 6))


def test_from_csr_validates_like_the_readers(multicover):
    data, indices, indptr, shape = multicover.coverage_csr()
    with pytest.raises(ValueError, match="cost"):
        osvp.Instance.from_csr(data, indices, indptr, shape, cost=[1, 1, -2, 1, 2, 3])
    with pytest.raises(ValueError, match="demand"):
        osvp.Instance.from_csr(data, indices, indptr, shape, demand=[4] * 8)
    dup = indices.copy()
    dup[1] = dup[0]
    with pytest.raises(ValueError):
        osvp.Instance.from_csr(data, dup, indptr, shape)


@pytest.mark.parametrize("fmt, suffix", [("native", ".osvp"), ("orlib", ".txt"), ("mtx", ".mtx")])
def test_readable_formats_round_trip(tmp_path, fmt, suffix):
    inst = random_instance(3, rows=30, columns=12, density=0.3)
    path = tmp_path / f"r{suffix}"
    osvp.write_instance(inst, str(path))  # the format from the extension
    back = osvp.read_instance(str(path), format=fmt)
    assert back.coverage_csr()[1].tolist() == inst.coverage_csr()[1].tolist()
    assert back.coverage_csr()[2].tolist() == inst.coverage_csr()[2].tolist()
    if fmt != "mtx":  # Matrix Market holds the matrix only (unit costs)
        assert back.cost.tolist() == inst.cost.tolist()
    assert back.demand.tolist() == inst.demand.tolist()


def test_native_format_keeps_everything(tmp_path, multicover):
    path = tmp_path / "m.osvp"
    osvp.write_instance(multicover, str(path))
    back = osvp.read_instance(str(path))
    assert back == multicover
    assert back.view_positions.tolist() == multicover.view_positions.tolist()
    assert back.element_positions.tolist() == multicover.element_positions.tolist()


@pytest.mark.parametrize("fmt, header", [("mps", "\nNAME small-multicover"), ("lp", "\\")])
def test_mps_and_lp_are_written(tmp_path, multicover, fmt, header):
    path = tmp_path / f"m.{fmt}"
    osvp.write_instance(multicover, str(path), format=fmt)
    text = path.read_text()
    assert header in text
    # One binary variable per column in both formats.
    assert all(f"x{j}" in text or f"x_{j}" in text or f"c{j}" in text for j in range(6)), text[:400]


def test_formats_listed():
    assert set(osvp.instance_formats()) == {"native", "orlib", "rail", "steiner", "mtx", "mps", "lp"}


def test_bad_file_raises_value_error_with_the_cli_message(tmp_path):
    path = tmp_path / "bad.txt"
    path.write_text("3 2\n1 1\n2 1 x\n")
    with pytest.raises(ValueError) as error:
        osvp.read_instance(str(path))
    cli = run_osvp("solve", str(path))
    assert cli.returncode != 0
    assert cli.stderr == f"osvp: error: {error.value}\n"
    assert str(error.value).startswith(f"{path}:")


def test_missing_file_raises_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such file"):
        osvp.read_instance(str(tmp_path / "none.txt"))
    with pytest.raises(OSError, match="cannot write"):
        osvp.write_instance(random_instance(1, 4, 3, 0.5), str(tmp_path / "no" / "dir" / "x.osvp"))


def test_unknown_format_is_a_value_error(multicover, tmp_path):
    with pytest.raises(ValueError, match="format 'xml' is not one of"):
        osvp.write_instance(multicover, str(tmp_path / "x"), format="xml")


def test_textbook_file_is_read_as_orlib(textbook):
    assert (textbook.num_rows, textbook.num_columns) == (6, 4)
    assert textbook.cost.tolist() == [4, 2, 2, 1]
    assert str(DATA).endswith("data")
