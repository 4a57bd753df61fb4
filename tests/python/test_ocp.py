"""The optimal-control engine from Python: built-in analytic problems solved, results as numpy arrays."""

import crutchgait_test_support as fixtures
import numpy as np
import pytest
from crutchgait._core import ocp


def test_lgr_matches_known_values():
    lgr = ocp.lgr(3)
    s6 = np.sqrt(6.0)
    np.testing.assert_allclose(lgr["points"], [-1.0, (1 - s6) / 5, (1 + s6) / 5], rtol=1e-14)
    np.testing.assert_allclose(lgr["weights"], [2 / 9, (16 + s6) / 18, (16 - s6) / 18], rtol=1e-14)
    assert lgr["differentiation"].shape == (3, 4)
    np.testing.assert_allclose(lgr["integration"][-1], lgr["weights"], rtol=1e-12)


def test_every_builtin_problem_is_listed_with_a_description():
    names = dict(fixtures.test_problems())
    assert {"lqr", "bryson_denham", "brachistochrone"} <= set(names)
    assert all(names.values())


@pytest.mark.parametrize("name", ["lqr", "brachistochrone", "bryson_denham"])
def test_solution_matches_the_analytic_one(name):
    r = fixtures.solve_test_problem(
        name, intervals=9, degree=4, ipopt_options={"tol": 1e-10, "bound_relax_factor": 0.0}
    )
    assert r.success and r.status == "optimal"
    assert r.analytic["objective_error"] < 1e-6
    assert r.analytic["state_error"] < 1e-4
    phase = r.phases[0]
    assert isinstance(phase.time, np.ndarray)
    assert phase.state_matrix.shape == (len(phase.time), len(phase.state_names))
    assert set(phase.states) == set(phase.state_names)
    assert phase.controls[phase.control_names[0]].shape == phase.control_time.shape
    assert sum(r.objective_terms.values()) == pytest.approx(r.objective, rel=1e-12)
    h = r.history
    assert h["iteration"][-1] == r.iterations
    assert h["objective"].shape == h["primal_infeasibility"].shape
    assert r.timing["nlp_evaluation"] <= r.timing["total"]
    assert r.linear_solver == "mumps"


def test_iteration_limit_and_bad_options():
    r = fixtures.solve_test_problem("brachistochrone", intervals=5, ipopt_options={"max_iter": 2})
    assert r.status == "maximum iterations" and not r.success
    assert r.iterations == 2
    with pytest.raises(ValueError, match="no_such_option"):
        fixtures.solve_test_problem("lqr", ipopt_options={"no_such_option": 1})
    with pytest.raises(ValueError, match="form"):
        fixtures.solve_test_problem("lqr", form="shooting")


def test_stop_file_interrupts(tmp_path):
    stop = tmp_path / "stop"
    stop.write_text("")
    r = fixtures.solve_test_problem("brachistochrone", intervals=5, stop_file=str(stop))
    assert r.status == "interrupted"
    assert r.stop_reason.startswith("stop file")
    assert np.all(np.isfinite(r.phases[0].state_matrix))


def test_derivative_check_passes():
    rep = fixtures.check_test_problem_derivatives("brachistochrone")
    assert rep["passed"], rep["report"]
    assert rep["checked_entries"] > 100
