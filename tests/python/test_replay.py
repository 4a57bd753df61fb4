"""Forward simulation of a solved cycle (Result.replay, crutchgait replay): interval by interval it reproduces
the mesh error the solve recorded, over the whole cycle it reports the open-loop drift; a folder without a
solution is one clear error."""

import subprocess
import sys

import crutchgait
import numpy as np
import pytest

SMALL = "[mesh]\nintervals = 12\n"


@pytest.fixture(scope="module")
def solved(tmp_path_factory):
    folder = tmp_path_factory.mktemp("replay") / "run"
    result = crutchgait.solve(SMALL, folder, progress=False, plots=False, animation=False)
    assert result.success, result.status
    return result


def test_replay_reproduces_the_recorded_mesh_error_and_reports_the_drift(solved):
    r = solved.replay()
    recorded = solved.mesh_error["intervals"]
    assert len(r["intervals"]) == len(recorded) == 12
    for mine, theirs in zip(r["intervals"], recorded, strict=True):
        assert mine["relative_error"] == pytest.approx(theirs["relative_error"], rel=1e-9, abs=1e-15)
        assert mine["state"] == theirs["state"]
    assert r["coordinates"] == list(r["drift"])
    assert r["q"].shape == r["q_solution"].shape == (len(r["time"]), len(r["coordinates"]))
    np.testing.assert_array_equal(r["q"][0], r["q_solution"][0])  # the replay starts on the solution
    assert all(d >= 0.0 for d in r["drift"].values())
    # Open loop, the motion leaves the solution within the cycle (a gait is unstable without feedback).
    assert max(r["drift"].values()) > np.radians(1.0)


def test_cli_replay_prints_both_views(solved):
    done = subprocess.run(
        [sys.executable, "-m", "crutchgait", "replay", str(solved.path)], capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    assert "interval by interval (12 intervals" in done.stdout
    assert "whole cycle from the initial state" in done.stdout


def test_cli_replay_of_a_folder_without_a_solution_is_one_line_exit_2(tmp_path):
    (tmp_path / "result.json").write_text("{}")
    done = subprocess.run(
        [sys.executable, "-m", "crutchgait", "replay", str(tmp_path)], capture_output=True, text=True
    )
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and "Traceback" not in done.stderr


def test_the_contact_laws_from_python_reproduce_the_written_forces(solved):
    physics = solved.physics()
    names = solved.replay()["coordinates"]
    q = solved.configuration_matrix(names)
    qd = np.column_stack([solved.speeds[n] for n in names])
    for k in range(len(solved.time)):
        forces = physics.contact_forces(q[k], qd[k])
        for row, contact in enumerate(physics.contact_names):
            np.testing.assert_allclose(forces[row], solved.grf[contact]["force"][k], atol=1e-6, rtol=1e-9)
    x = np.zeros(len(physics.state_names))
    u = np.zeros(len(physics.control_names))
    assert np.all(np.isfinite(physics.state_derivative(x + 0.01, u)))
    with pytest.raises(ValueError, match="the state vector has 3 entries, expected"):
        physics.state_derivative(x[:3], u)


def test_mesh_refinement_meets_its_tolerance_and_the_replay_uses_the_refined_mesh(tmp_path):
    config = SMALL + "refine = true\ntolerance = 0.05\nmax_passes = 4\n"
    result = crutchgait.solve(config, tmp_path / "refined", progress=False, plots=False, animation=False)
    assert result.success, result.status
    mesh = result.metadata["mesh"]
    refinement = mesh["refinement"]
    passes = refinement["passes"]
    assert refinement["stop_reason"] == "tolerance met", passes
    assert len(passes) >= 2 and passes[0]["intervals"] == 12
    assert [p["intervals"] for p in passes] == sorted(p["intervals"] for p in passes)
    assert passes[-1]["max_error"] <= 0.05 < passes[0]["max_error"]
    assert result.mesh_error["max_relative_error"] == passes[-1]["max_error"]
    assert result.iterations == sum(p["iterations"] for p in passes)
    assert mesh["intervals"] == passes[-1]["intervals"] == len(result.mesh_error["intervals"])
    # The first mesh's breaks (the contact schedule's window edges among them) are all still breaks.
    first = crutchgait.solve(
        SMALL + "max_passes = 0\n", tmp_path / "first", progress=False, plots=False, animation=False
    )
    assert set(first.metadata["mesh"]["breaks"]) <= set(mesh["breaks"])
    assert len(result.replay()["intervals"]) == mesh["intervals"]
