"""plan(): the same plan.json as `osvp plan`; robot-frame poses and poses.yaml."""

import json

import numpy as np
import pytest

import osvp
from conftest import run_osvp

SMALL = {"grid": 20, "views": 40, "alpha": 2}
SMALL_FLAGS = ["--grid", "20", "--views", "40", "--alpha", "2"]
POSE = [0.6, -0.2, 0.15, 0.9, 0.1, -0.2, 0.3]


def without_times(value):
    """plan.json without the wall-clock fields, which differ between two runs: times, and the
    solver's remaining time limit."""
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items()
                if k not in ("seconds", "times_s", "time_limit") and not k.startswith("time_")
                and not k.endswith("_seconds")}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def test_plan_equals_the_cli_plan_json(tmp_path):
    cli = run_osvp("plan", *SMALL_FLAGS, "--out", str(tmp_path / "cli"))
    assert cli.returncode == 0, cli.stderr
    from_cli = json.loads((tmp_path / "cli" / "plan.json").read_text())
    from_python = osvp.plan("builtin:default", **SMALL)
    assert without_times(from_python) == without_times(from_cli)
    assert from_python["format"] == "osvp-plan" and len(from_python["views"]) >= 2
    assert from_python["solver"]["status"] == "optimal"


def test_plan_writes_the_outputs_with_a_robot_pose(tmp_path):
    out = tmp_path / "plan"
    p = osvp.plan(out=str(out), object_pose=POSE, base_frame="world", **SMALL)
    for name in ("plan.json", "transforms.json", "views.ply", "path.ply", "prior.bt", "plan.svg",
                 "poses.yaml"):
        assert (out / name).exists(), name
    assert without_times(json.loads((out / "plan.json").read_text())) == without_times(p)
    assert p["robot_frame"]["frame_id"] == "world"
    assert p["parameters"]["object_pose"]["position_m"] == POSE[:3]


def quaternion_matrix(w, x, y, z):
    """Rotation matrix of a unit quaternion, written out (independent of osvp and Eigen)."""
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def test_poses_yaml_parses_and_matches_the_plan(tmp_path):
    import yaml  # python3-yaml (scripts/setup-debian.sh)
    out = tmp_path / "plan"
    p = osvp.plan(out=str(out), object_pose=POSE, object_radius=0.08, **SMALL)
    poses = yaml.safe_load((out / "poses.yaml").read_text())
    assert poses["format"] == "osvp-poses" and poses["frame_id"] == "base_link"
    assert poses["units"]["position"] == "m"
    q = np.array(POSE[3:]) / np.linalg.norm(POSE[3:])
    r_object = quaternion_matrix(*q)
    assert len(poses["views"]) == len(p["views"])
    for k, (v, pv) in enumerate(zip(poses["views"], p["views"])):
        assert v["order"] == k and v["candidate"] == pv["candidate"]
        position = [v["position"][a] for a in "xyz"]
        o = v["orientation"]
        # Base frame = object pose composed with the object-frame pose (metres).
        expected = r_object @ (0.08 * np.array(pv["position"])) + POSE[:3]
        assert np.allclose(position, expected, atol=1e-12)
        assert np.allclose(position, pv["position_base_m"], atol=0)
        r_camera = np.array(pv["camera_to_world"])[:3, :3]
        r = quaternion_matrix(o["w"], o["x"], o["y"], o["z"])
        assert np.allclose(r, r_object @ r_camera, atol=1e-12)
        assert all(isinstance(o[a], float) for a in "xyzw")
    # Waypoints: as many as the path has, from the first view to the last.
    waypoints = np.array([[w[a] for a in "xyz"] for w in poses["waypoints"]])
    assert len(waypoints) == p["path"]["waypoints"] >= 2
    assert np.allclose(waypoints[0], p["views"][0]["position_base_m"], atol=1e-12)
    assert np.allclose(waypoints[-1], p["views"][-1]["position_base_m"], atol=1e-12)
    # The path length in metres is the polyline's length (the object pose is rigid).
    length = np.linalg.norm(np.diff(waypoints, axis=0), axis=1).sum()
    assert length == pytest.approx(p["movement_cost_m"], rel=1e-2)


def test_plan_errors():
    with pytest.raises(TypeError, match="unexpected keyword argument 'alpah'"):
        osvp.plan(alpah=3)
    with pytest.raises(ValueError, match="^alpha must be at least 1$"):
        osvp.plan(alpha=0)
    with pytest.raises(ValueError, match="quaternion QW QX QY QZ must not be zero"):
        osvp.plan(object_pose=[0, 0, 0, 0, 0, 0, 0], **SMALL)
    with pytest.raises(ValueError, match="--planner 'best' is not one of ours, random, pattern"):
        osvp.plan(planner="best")
    with pytest.raises(FileNotFoundError):
        osvp.plan("no-such-mesh.ply")
