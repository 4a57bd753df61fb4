"""Independent verification: our inverse dynamics against Pinocchio's on the exported URDF.

Each model (random trees with multi-step joints, welds and locked steps; the 2D, 2.5D and 3D reference
subjects) is exported to URDF, loaded with pinocchio.buildModelFromUrdf, given our gravity, and its
coordinates are mapped by joint name (the exporter names every moving joint after its coordinate).
Inverse-dynamics torques must agree to a relative error of 1e-9 at 24 random states per model; the mass
matrices (CRBA) and torques with an external force and moment must agree to the same tolerance.
"""

from __future__ import annotations

import crutchgait
import crutchgait_test_support as fixtures
import numpy as np
import pinocchio as pin
import pytest

STATES = 24
RELATIVE_TOLERANCE = 1e-9


class PinocchioReference:
    """Pinocchio's dynamics of a URDF, indexed like our coordinates."""

    def __init__(self, urdf_path: str, coordinate_names: list[str], gravity: np.ndarray):
        self.model = pin.buildModelFromUrdf(str(urdf_path))
        self.data = self.model.createData()
        self.model.gravity.linear = np.asarray(gravity, dtype=float)
        assert self.model.nq == len(coordinate_names) == self.model.nv
        self.index = np.empty(len(coordinate_names), dtype=int)
        for i, name in enumerate(coordinate_names):
            assert self.model.existJointName(name), f"URDF has no joint named after coordinate {name!r}"
            joint = self.model.joints[self.model.getJointId(name)]
            assert joint.nq == 1 and joint.nv == 1, f"joint {name!r} is not single-DOF in Pinocchio"
            self.index[i] = joint.idx_q

    def _to_pin(self, x: np.ndarray) -> np.ndarray:
        out = np.empty(self.model.nq)
        out[self.index] = x
        return out

    def inverse_dynamics(self, q, qd, qdd, external=None) -> np.ndarray:
        q, v, a = (self._to_pin(np.asarray(x, dtype=float)) for x in (q, qd, qdd))
        if external is None:
            tau = pin.rnea(self.model, self.data, q, v, a)
        else:
            tau = pin.rnea(self.model, self.data, q, v, a, self._joint_forces(q, external))
        return np.asarray(tau)[self.index]

    def mass_matrix(self, q) -> np.ndarray:
        m = np.asarray(pin.crba(self.model, self.data, self._to_pin(np.asarray(q, dtype=float))))
        m = np.triu(m) + np.triu(m, 1).T
        return m[np.ix_(self.index, self.index)]

    def _joint_forces(self, q, external) -> list:
        """External forces (world force and moment at a body point) as Pinocchio joint-frame wrenches."""
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        forces = [pin.Force.Zero() for _ in range(self.model.njoints)]
        for e in external:
            frame_id = self.model.getFrameId(e["body"], pin.FrameType.BODY)
            frame = self.model.frames[frame_id]
            point_world = self.data.oMf[frame_id].act(np.asarray(e.get("point", np.zeros(3)), dtype=float))
            force = np.asarray(e["force"], dtype=float)
            moment = np.asarray(e.get("moment", np.zeros(3)), dtype=float)
            wrench_at_world_origin = pin.Force(force, moment + np.cross(point_world, force))
            forces[frame.parentJoint] += self.data.oMi[frame.parentJoint].actInv(wrench_at_world_origin)
        return forces


def relative_error(ours: np.ndarray, reference: np.ndarray) -> float:
    return float(np.max(np.abs(ours - reference)) / np.max(np.abs(reference)))


def random_states(model, seed: int):
    rng = np.random.default_rng(seed)
    lower, upper = model.bounds()
    lower, upper = np.maximum(lower, -3.0), np.minimum(upper, 3.0)
    q = rng.uniform(lower, upper, (STATES, model.nq))
    return q, rng.uniform(-2, 2, (STATES, model.nq)), rng.uniform(-5, 5, (STATES, model.nq))


MODELS = {
    **{f"random{seed}": (lambda seed=seed: fixtures.random_model(seed, 14)) for seed in (1, 2, 3, 7, 11)},
    **{
        f"{subject}-{dimension}": (lambda s=subject, d=dimension: crutchgait.reference_model(s, d))
        for subject in ("female_160cm_60kg", "male_185cm_80kg")
        for dimension in ("2d", "2.5d", "3d")
    },
}


@pytest.fixture(scope="module", params=sorted(MODELS))
def pair(request, tmp_path_factory):
    model = MODELS[request.param]()
    path = tmp_path_factory.mktemp("urdf") / f"{request.param}.urdf"
    model.export_urdf(str(path))
    return model, PinocchioReference(path, list(model.coordinate_names), model.gravity)


def test_inverse_dynamics_matches_pinocchio(pair):
    model, reference = pair
    q, qd, qdd = random_states(model, seed=5)
    tau = model.inverse_dynamics(q, qd, qdd)
    errors = [relative_error(tau[k], reference.inverse_dynamics(q[k], qd[k], qdd[k])) for k in range(STATES)]
    assert max(errors) <= RELATIVE_TOLERANCE, f"max relative error {max(errors):.3e}"


def test_mass_matrix_matches_pinocchio(pair):
    model, reference = pair
    q, _, _ = random_states(model, seed=6)
    for k in range(4):
        assert relative_error(model.mass_matrix(q[k]), reference.mass_matrix(q[k])) <= RELATIVE_TOLERANCE


def test_external_force_matches_pinocchio(pair):
    model, reference = pair
    q, qd, qdd = random_states(model, seed=7)
    bodies = list(model.body_names)
    external = [
        {
            "body": bodies[-1],
            "point": [0.1, -0.2, 0.05],
            "force": [30.0, -400.0, 25.0],
            "moment": [1.0, -2.0, 0.5],
        },
        {"body": bodies[len(bodies) // 2], "point": [-0.05, 0.1, 0.0], "force": [-10.0, 150.0, 5.0]},
    ]
    for k in range(4):
        tau = model.inverse_dynamics(q[k], qd[k], qdd[k], external_forces=external)
        expected = reference.inverse_dynamics(q[k], qd[k], qdd[k], external)
        assert relative_error(tau, expected) <= RELATIVE_TOLERANCE
        # The force must matter, or the comparison would not test it.
        assert relative_error(model.inverse_dynamics(q[k], qd[k], qdd[k]), expected) > 1e-6
