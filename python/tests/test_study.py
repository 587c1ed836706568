"""Studies as rows pandas takes: study() and read_study_csv() agree with `osvp study`."""

import pytest

import osvp
from conftest import DATA, run_osvp



def spec():
    return {"objects": [str(DATA / "textbook-greedy.txt")], "solvers": ["greedy", "exact"],
            "alphas": [1], "beta_modes": ["none"]}


def test_study_rows_are_typed_dicts_and_match_the_cli(tmp_path):
    rows = osvp.study(spec())
    assert [r["solver"] for r in rows] == ["greedy", "exact"]
    # Hand-checked in test_solve.py: greedy 5, optimum 4.
    assert [r["objective"] for r in rows] == [5, 4]
    assert [r["status"] for r in rows] == ["feasible", "optimal"]
    assert all(isinstance(r["objective"], int) for r in rows)
    path = tmp_path / "study.csv"
    cli = run_osvp("study", "--objects", str(DATA / "textbook-greedy.txt"), "--solvers",
                   "greedy,exact", "--alphas", "1", "--beta-modes", "none", "-o", str(path))
    assert cli.returncode == 0, cli.stderr
    read = osvp.read_study_csv(str(path))
    assert len(read) == 2 and list(read[0]) == list(rows[0])

    def stable(r):
        return {k: v for k, v in r.items() if not k.startswith("time_")}
    assert [stable(r) for r in read] == [stable(r) for r in rows]


def test_rows_go_into_pandas():
    import pandas  # python3-pandas (scripts/setup-debian.sh)

    frame = pandas.DataFrame(osvp.study(spec()))
    assert frame.shape[0] == 2 and frame["objective"].tolist() == [5, 4]


def test_study_errors(tmp_path):
    with pytest.raises(ValueError, match="solver"):
        osvp.study({**spec(), "solvers": ["simplex"]})
    bad = tmp_path / "bad.csv"
    bad.write_text('a,b\n1,"2\n')
    with pytest.raises(ValueError, match=f"^{bad}:2: "):
        osvp.read_study_csv(str(bad))
