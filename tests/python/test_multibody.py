"""The multibody layer from Python: vectorized evaluation agrees with single states and with physics."""

import crutchgait_test_support as fixtures
import numpy as np
import pytest


@pytest.fixture(scope="module")
def model():
    return fixtures.random_model(21, 8)


def random_states(model, n, seed=0):
    rng = np.random.default_rng(seed)
    return [rng.uniform(-1, 1, (n, model.nq)) for _ in range(3)]


def test_batch_equals_single_states(model):
    q, qd, qdd = random_states(model, 4)
    tau = model.inverse_dynamics(q, qd, qdd)
    assert tau.shape == (4, model.nq)
    for k in range(4):
        np.testing.assert_allclose(model.inverse_dynamics(q[k], qd[k], qdd[k]), tau[k], rtol=0, atol=1e-12)


def test_forward_dynamics_inverts_inverse_dynamics(model):
    q, qd, qdd = random_states(model, 5, seed=1)
    tau = model.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(model.forward_dynamics(q, qd, tau), qdd, atol=1e-9)


def test_mass_matrix_is_symmetric_positive_definite_and_matches_inverse_dynamics(model):
    q, qd, qdd = random_states(model, 3, seed=2)
    m = model.mass_matrix(q)
    assert m.shape == (3, model.nq, model.nq)
    zero = np.zeros_like(q)
    h = model.inverse_dynamics(q, qd, zero)
    for k in range(3):
        np.testing.assert_allclose(m[k], m[k].T, atol=1e-12)
        assert np.linalg.eigvalsh(m[k]).min() > 0
        np.testing.assert_allclose(
            m[k] @ qdd[k] + h[k], model.inverse_dynamics(q[k], qd[k], qdd[k]), atol=1e-9
        )


def test_kinetic_energy_is_half_qd_m_qd(model):
    q, qd, _ = random_states(model, 1, seed=3)
    m = model.mass_matrix(q[0])
    assert model.kinetic_energy(q[0], qd[0]) == pytest.approx(0.5 * qd[0] @ m @ qd[0], rel=1e-12)


def test_external_force_adds_minus_jacobian_transpose(model):
    q, qd, qdd = random_states(model, 2, seed=4)
    body = model.body_names[-1]
    force = np.array([1.0, -30.0, 4.0])
    tau0 = model.inverse_dynamics(q, qd, qdd)
    tau1 = model.inverse_dynamics(q, qd, qdd, [{"body": body, "force": force}])
    # The force acts at the body origin: its virtual work is force . d(origin)/dq.
    h = 1e-6
    for k in range(2):
        jac = np.empty((3, model.nq))
        for i in range(model.nq):
            dq = np.zeros(model.nq)
            dq[i] = h
            p_plus = model.forward_kinematics(q[k] + dq)[body]["position"]
            p_minus = model.forward_kinematics(q[k] - dq)[body]["position"]
            jac[:, i] = (p_plus - p_minus) / (2 * h)
        np.testing.assert_allclose(tau1[k] - tau0[k], -jac.T @ force, atol=1e-6)


def test_bad_shapes_and_names_are_clear_errors(model):
    q, qd, qdd = random_states(model, 2)
    with pytest.raises(ValueError, match=r"qd: expected shape"):
        model.inverse_dynamics(q, qd[:, :2], qdd)
    with pytest.raises(ValueError, match=r"qdd: has 1 rows, expected 2"):
        model.inverse_dynamics(q, qd, qdd[:1])
    with pytest.raises(ValueError, match=r"no body named 'nose'"):
        model.inverse_dynamics(q, qd, qdd, [{"body": "nose", "force": [0, 1, 0]}])
    with pytest.raises(ValueError, match=r"unknown key 'forse'"):
        model.inverse_dynamics(q, qd, qdd, [{"body": model.body_names[0], "forse": [0, 1, 0]}])
