"""Independent verification with OpenSim's own readers (the PyPI package `opensim`, test-only).

Two real (coarse, few-iteration) solves leave result folders: a 2D swing-through with ideal torques and a
3D three-point gait with muscle torque generators (which adds activations and MTG components). Then:

- every .sto/.mot of the folder parses with OpenSim's TimeSeriesTable and Storage readers, with the same
  column labels and the same values that crutchgait.load_result gives;
- OpenSim's ExternalLoads, read from external_loads.xml, finds every column of external_loads.mot by the
  external-loads naming and gives back the same force, point and torque per body (a foot's calcn and toes
  separately), and the bodies' loads add up to each contact's force in grf.mot;
- OpenSim's InverseDynamicsSolver at the exact q, qdot, qddot of the result with those loads reproduces
  torques.sto (inverse-dynamics torques and pelvis residuals) on every coordinate and every row within
  1e-6 N m;
- OpenSim's JointReaction analysis, with those loads and every coordinate's generalized force applied
  through CoordinateActuators at the result's q and qdot, reproduces joint_loads.sto (every joint, in the
  child's frame and in ground, every row) within 1e-8 (N, N m, m) + 1e-12 relative;
- the exported model.osim loads with opensim.Model and initSystem(); with the .mot applied through
  OpenSim's own degree conversion, body origins, orientations, markers and the centre of mass in ground
  match our forward kinematics to 1e-9 at sample frames;
- the exporter's mapping of joint step sequences onto CustomJoints (locked steps before, between and after
  the driven ones, offsets with rotations) holds in OpenSim for positions, velocities and kinetic energy at
  random states, for a purpose-made model file and for the reference subjects' models. (Velocities catch what
  positions cannot: Simbody's FunctionBased mobilizer leaves Constant rotation angles out of its velocity
  Jacobian, so the exporter must not write locked rotations between driven ones as Constant axes.)
"""

from __future__ import annotations

import crutchgait
import numpy as np
import pytest
from crutchgait import _core
from crutchgait.results import read_storage

osim = pytest.importorskip("opensim")  # CI installs it (scripts/requirements.txt); a convenience for dev

osim.Logger.setLevelString("warn")

POSITION_TOLERANCE = 1e-9  # m
SAMPLE_FRAMES = 5

CASES = {
    "2d_swing_through_torque": "[mesh]\nintervals = 6\n[solver]\nmax_iterations = 3\n",
    "3d_three_point_mtg": (
        '[model]\ndimension = "3d"\n[gait]\npattern = "three-point"\n[actuation]\ntype = "mtg"\n'
        "[mesh]\nintervals = 6\n[solver]\nmax_iterations = 2\n"
    ),
}


@pytest.fixture(scope="module", params=sorted(CASES))
def folder(request, tmp_path_factory):
    out = tmp_path_factory.mktemp(request.param) / "run"
    crutchgait.solve(CASES[request.param], out, progress=False, plots=False, animation=False)
    return out


def _expected_columns(folder) -> dict[str, dict[str, np.ndarray]]:
    """Per storage file: column name -> values (SI, as crutchgait.load_result reads them)."""
    r = crutchgait.load_result(folder)
    torques = {f"{n}_id": v for n, v in r.torques_id.items()}
    torques |= {f"{n}_actuator": v for n, v in r.torques_actuator.items()}
    torques |= {f"{n}_passive": v for n, v in r.torques_passive.items()}
    torques |= {f"{n}_residual": v for n, v in r.residuals.items()}

    def wrench_columns(loads):
        out = {}
        for name, g in loads.items():
            for key, prefix in (("force", "_force_v"), ("point", "_force_p"), ("torque", "_torque_")):
                out |= {f"{name}{prefix}{axis}": g[key][:, a] for a, axis in enumerate("xyz")}
        return out

    expected = {
        "coordinates.mot": r.coordinates,
        "speeds.sto": r.speeds,
        "accelerations.sto": r.accelerations,
        "torques.sto": torques,
        "grf.mot": wrench_columns(r.grf),
        "external_loads.mot": wrench_columns(r.body_loads),
        "activations.sto": r.activations,
        "mtg_components.sto": r.mtg_components,
    }
    expected["trajectory.sto"] = _trajectory_columns(folder, r)
    expected["joint_loads.sto"] = {
        f"{joint}_on_{load['child']}_in_{frame}_{quantity[0]}{axis}": load[key][quantity][:, a]
        for joint, load in r.joint_loads.items()
        for key, frame in (("in_child", load["child"]), ("in_ground", "ground"))
        for quantity in ("force", "moment", "point")
        for a, axis in enumerate("xyz")
    }
    # The OCP's own variables are not part of the Result object: compare with the plain reader.
    for stem in ("states.sto", "controls.sto"):
        _, columns, data = read_storage(folder / stem)
        expected[stem] = {name: data[:, i] for i, name in enumerate(columns) if i > 0}
    return {file: columns for file, columns in expected.items() if columns}


def _actuators(model) -> dict[str, float]:
    """The exported model's CoordinateActuators: coordinate name -> optimal force."""
    out = {}
    for force in model.getForceSet():
        actuator = osim.CoordinateActuator.safeDownCast(force)
        if actuator is not None:
            out[actuator.get_coordinate()] = actuator.getOptimalForce()
    return out


def _trajectory_columns(folder, r) -> dict[str, np.ndarray]:
    """trajectory.sto as OpenSim names it: each coordinate's state paths (taken from OpenSim's own model),
    then the actuators' controls, torque / optimal force."""
    model = osim.Model(str(folder / "model.osim"))
    model.initSystem()
    coordinates = model.getCoordinateSet()
    columns = {}
    for variable, series in (("value", r.coordinates), ("speed", r.speeds)):
        for name, values in series.items():
            columns[f"{coordinates.get(name).getAbsolutePathString()}/{variable}"] = values
    for name, force in _actuators(model).items():
        columns[f"/forceset/{name}_actuator"] = (1.0 / force) * r.torques_actuator[name]
    return columns


def _rotational(model) -> set[str]:
    cs = model.getCoordinateSet()
    return {
        cs.get(i).getName()
        for i in range(cs.getSize())
        if cs.get(i).getMotionType() == osim.Coordinate.Rotational
    }


def _labels(storage) -> list[str]:
    labels = storage.getColumnLabels()
    return [labels.get(i) for i in range(labels.getSize())]


def _row(storage, k: int) -> np.ndarray:
    data = storage.getStateVector(k).getData()
    return np.array([data.get(i) for i in range(data.getSize())])


def _matrix(m) -> np.ndarray:
    return np.array([[m.get(i, j) for j in range(3)] for i in range(3)])


def _assert_same_poses(model, state, ours, q, where: str) -> None:
    """Body origins and rotations and marker positions in OpenSim's realized `state` equal ours at q."""
    poses = ours.forward_kinematics(q)
    for body in model.getBodySet():
        pose = body.getTransformInGround(state)
        np.testing.assert_allclose(
            pose.p().to_numpy(),
            poses[body.getName()]["position"],
            rtol=0,
            atol=POSITION_TOLERANCE,
            err_msg=f"{where}: {body.getName()} origin",
        )
        np.testing.assert_allclose(_matrix(pose.R()), poses[body.getName()]["rotation"], rtol=0, atol=1e-12)
    points = ours.point_positions(q)
    for marker in model.getMarkerSet():
        np.testing.assert_allclose(
            marker.getLocationInGround(state).to_numpy(),
            points[marker.getName()],
            rtol=0,
            atol=POSITION_TOLERANCE,
            err_msg=f"{where}: marker {marker.getName()}",
        )


def test_every_storage_file_reads_in_opensim_with_our_labels_and_values(folder):
    expected = _expected_columns(folder)
    files = sorted(p.name for p in folder.iterdir() if p.suffix in (".sto", ".mot"))
    assert files == sorted(expected), "a storage file of the folder is not covered by this test"
    rotational = _rotational(osim.Model(str(folder / "model.osim")))
    time = crutchgait.load_result(folder).time
    for file in files:
        table = osim.TimeSeriesTable(str(folder / file))
        header, columns, _ = read_storage(folder / file)
        labels = list(table.getColumnLabels())
        assert labels == list(expected[file]) == columns[1:], file
        assert table.getTableMetaDataAsString("inDegrees") == header["inDegrees"]
        assert table.getTableMetaDataAsString("status") == header["status"]
        in_degrees = header["inDegrees"] == "yes"
        assert in_degrees == (file == "coordinates.mot")
        values = table.getMatrix().to_numpy()
        table_time = np.asarray(table.getIndependentColumn())
        if file != "controls.sto":  # controls are at the collocation points, the rest at the state nodes
            np.testing.assert_array_equal(table_time, time, err_msg=file)
        for j, name in enumerate(labels):
            column = values[:, j]
            if in_degrees and name in rotational:
                column = np.radians(column)
            np.testing.assert_allclose(column, expected[file][name], rtol=1e-15, atol=0, err_msg=name)

        storage = osim.Storage(str(folder / file))
        assert storage.getSize() == table.getNumRows()
        assert _labels(storage) == ["time", *labels]
        assert storage.isInDegrees() == in_degrees
        last = storage.getSize() - 1
        np.testing.assert_array_equal(_row(storage, last), values[last], err_msg=file)


def test_exported_model_has_an_actuator_per_actuated_coordinate_with_the_torque_bound(folder):
    r = crutchgait.load_result(folder)
    actuators = _actuators(osim.Model(str(folder / "model.osim")))
    assert list(actuators) == list(r.torques_actuator)  # every coordinate but the pelvis's, in order
    actuation = r.metadata["config"]["actuation"]
    if actuation["type"] != "mtg":  # ideal torques, whatever their dynamics
        assert set(actuators.values()) == {actuation["max_torque"]}
    else:  # MTG: each pair's larger maximal isometric torque, subject-scaled: differs by joint
        assert all(force > 0 for force in actuators.values())
        assert len(set(actuators.values())) > 1


def test_trajectory_opens_as_a_moco_trajectory_with_the_states_of_states_sto(folder):
    trajectory = osim.MocoTrajectory(str(folder / "trajectory.sto"))
    r = crutchgait.load_result(folder)
    _, columns, states = read_storage(folder / "states.sto")
    coordinates = list(r.coordinates)
    assert trajectory.getNumTimes() == len(states) == len(r.time)
    np.testing.assert_array_equal(trajectory.getTimeMat(), states[:, 0])
    names = list(trajectory.getStateNames())
    assert len(names) == 2 * len(coordinates)
    assert list(trajectory.getControlNames()) == [f"/forceset/{c}_actuator" for c in r.torques_actuator]
    assert len(trajectory.getMultiplierNames()) == len(trajectory.getParameterNames()) == 0
    values = trajectory.getStatesTrajectoryMat()
    for j, name in enumerate(names):
        coordinate, variable = name.split("/")[-2:]
        ours = states[:, columns.index(coordinate if variable == "value" else f"{coordinate}_speed")]
        np.testing.assert_array_equal(values[:-1, j], ours[:-1], err_msg=name)
        # The last row is the first one shifted by the stride (docs/results.md), which the periodicity
        # constraints make the last state node's up to their violation.
        assert values[-1, j] == pytest.approx(ours[-1], abs=1e-6), name


def test_moco_tracking_study_on_the_exported_model_and_trajectory_initialises(folder):
    path = str(folder / "trajectory.sto")
    trajectory = osim.MocoTrajectory(path)
    study = osim.MocoStudy()
    problem = study.updProblem()
    problem.setModelProcessor(osim.ModelProcessor(str(folder / "model.osim")))
    time = trajectory.getTimeMat()
    problem.setTimeBounds(float(time[0]), float(time[-1]))
    tracking = osim.MocoStateTrackingGoal("tracking")
    tracking.setReference(osim.TableProcessor(trajectory.exportToStatesTable()))
    problem.addGoal(tracking)
    problem.addGoal(osim.MocoControlGoal("effort", 1e-3))
    representation = problem.createRep()
    assert trajectory.isCompatible(representation, False, True)  # same states and controls, by name
    solver = study.initCasADiSolver()
    solver.set_num_mesh_intervals(4)
    guess = solver.createGuess()
    assert guess.getNumStates() == trajectory.getNumStates()
    assert list(guess.getControlNames()) == list(trajectory.getControlNames())
    solver.setGuess(trajectory)  # the solver accepts the trajectory as its initial guess


def _model_with_external_loads(folder):
    model = osim.Model(str(folder / "model.osim"))
    loads = osim.ExternalLoads(str(folder / "external_loads.xml"), True)
    model.addModelComponent(loads)
    return model, loads


def test_external_loads_apply_each_body_its_own_load(folder):
    r = crutchgait.load_result(folder)
    labels = set(osim.TimeSeriesTable(str(folder / "external_loads.mot")).getColumnLabels())
    model, loads = _model_with_external_loads(folder)
    assert loads.getDataFileName() == "external_loads.mot"
    assert sorted(loads.get(i).getName() for i in range(loads.getSize())) == sorted(r.body_loads)
    model.initSystem()  # connects every ExternalForce to its body and its columns
    for i in range(loads.getSize()):
        force = loads.get(i)
        name = force.getName()
        assert force.get_applied_to_body() == name and model.getBodySet().contains(name)
        for identifier in (force.getForceIdentifier(), force.getPointIdentifier()):
            assert {identifier + a for a in "xyz"} <= labels
        assert {force.getTorqueIdentifier() + a for a in "xyz"} <= labels
        scale = max(1.0, np.abs(r.body_loads[name]["force"]).max())
        for k, t in enumerate(r.time):
            for key, value in (
                ("force", force.getForceAtTime(t)),
                ("point", force.getPointAtTime(t)),
                ("torque", force.getTorqueAtTime(t)),
            ):
                expected = r.body_loads[name][key][k]
                np.testing.assert_allclose(
                    value.to_numpy(), expected, rtol=0, atol=1e-12 * scale, err_msg=f"{name} {key}"
                )
    # The bodies' loads add up to each contact's force (grf.mot).
    for contact in r.contacts:
        total = sum(r.body_loads[b]["force"] for b in contact["bodies"])
        np.testing.assert_allclose(total, r.grf[contact["name"]]["force"], rtol=0, atol=1e-9)


def _speed_indices(model, state) -> dict[str, int]:
    """Each coordinate's index in the state's generalized speeds (found by setting its speed alone)."""
    coordinates = list(model.getCoordinateSet())
    index = {}
    for c in coordinates:
        for other in coordinates:
            other.setSpeedValue(state, 0.0)
        c.setSpeedValue(state, 1.0)
        index[c.getName()] = int(np.argmax(np.abs(state.getU().to_numpy())))
    return index


def test_opensim_inverse_dynamics_reproduces_our_torques_with_the_exported_loads(folder):
    """OpenSim's InverseDynamicsSolver at the exact q, qdot, qddot of the result, with external_loads.xml
    applied, gives torques.sto's inverse-dynamics torques (and pelvis residuals) on every coordinate and
    every row."""
    r = crutchgait.load_result(folder)
    model, _ = _model_with_external_loads(folder)
    state = model.initSystem()
    coordinates = list(model.getCoordinateSet())
    speed_index = _speed_indices(model, state)
    solver = osim.InverseDynamicsSolver(model)
    ours = r.torques_id | r.residuals
    assert set(ours) == {c.getName() for c in coordinates}
    for k, t in enumerate(r.time):
        state.setTime(t)
        for c in coordinates:
            c.setValue(state, r.coordinates[c.getName()][k], False)
            c.setSpeedValue(state, r.speeds[c.getName()][k])
        model.realizeVelocity(state)
        udot = osim.Vector(state.getNU(), 0.0)
        for c in coordinates:
            udot.set(speed_index[c.getName()], r.accelerations[c.getName()][k])
        tau = solver.solve(state, udot).to_numpy()
        for c in coordinates:
            theirs, mine = tau[speed_index[c.getName()]], ours[c.getName()][k]
            assert abs(theirs - mine) < 1e-6, f"{c.getName()} at t = {t}: OpenSim {theirs}, ours {mine}"


def test_osim_model_with_the_motion_applied_matches_our_kinematics(folder):
    r = crutchgait.load_result(folder)
    ours = r.model()
    model = osim.Model(str(folder / "model.osim"))
    state = model.initSystem()
    coordinates = model.getCoordinateSet()
    assert sorted(coordinates.get(i).getName() for i in range(coordinates.getSize())) == sorted(
        ours.coordinate_names
    )
    assert sorted(b.getName() for b in model.getBodySet()) == sorted(ours.body_names)
    assert model.getTotalMass(state) == pytest.approx(ours.total_mass, rel=1e-14)

    motion = osim.Storage(str(folder / "coordinates.mot"))
    assert motion.isInDegrees()  # the header says inDegrees=yes: OpenSim converts with the model
    model.getSimbodyEngine().convertDegreesToRadians(motion)
    labels = _labels(motion)[1:]
    q_ours = r.configuration_matrix(ours.coordinate_names)
    for k in np.unique(np.linspace(0, motion.getSize() - 1, SAMPLE_FRAMES).round().astype(int)):
        assert motion.getStateVector(int(k)).getTime() == r.time[k]
        for name, value in zip(labels, _row(motion, int(k)), strict=True):
            coordinates.get(name).setValue(state, value, False)
        model.realizePosition(state)
        _assert_same_poses(model, state, ours, q_ours[k], f"frame {k}")
        np.testing.assert_allclose(
            model.calcMassCenterPosition(state).to_numpy(),
            ours.center_of_mass(q_ours[k]),
            rtol=0,
            atol=POSITION_TOLERANCE,
        )


# A model file whose joints need every case of the exporter's mapping: translations then rotations from
# ground; locked steps before, between and after the driven ones (a locked rotation also turns the later
# translation axes); a locked rotation between driven rotations; offsets with rotations; a weld.
TRICKY_MODEL = """
[model]
format_version = 1
name = "mapping_cases"

[[bodies]]
name = "base"
mass = 3.0
com = [0.01, -0.05, 0.02]
inertia = [0.05, 0.04, 0.06, 0.001, -0.002, 0.003]

[[bodies]]
name = "arm"
mass = 1.2
com = [0.0, -0.2, 0.01]
inertia = [0.02, 0.005, 0.021, 0.0, 0.001, 0.0]

[[bodies]]
name = "hand"
mass = 0.4
com = [0.03, -0.04, 0.0]
inertia = [0.002, 0.001, 0.0025, 0.0001, 0.0, 0.0]

[[bodies]]
name = "tool"
mass = 0.3
com = [0.1, 0.0, 0.0]
inertia = [0.0005, 0.002, 0.002, 0.0, 0.0, 0.0]

[[joints]]
name = "free"
parent = "ground"
child = "base"
location_in_parent = [0.1, 0.9, -0.05]
orientation_in_parent = [0.1, -0.2, 0.3]
steps = [
  { type = "translation", axis = [1.0, 0.0, 0.0], coordinate = "tx", range = [-2.0, 2.0] },
  { type = "translation", axis = [0.0, 1.0, 0.2], coordinate = "ty", range = [-2.0, 2.0] },
  { type = "rotation", axis = [0.0, 0.0, 1.0], coordinate = "rz", range = [-3.0, 3.0] },
  { type = "rotation", axis = [1.0, 0.0, 0.0], coordinate = "rx", range = [-3.0, 3.0] },
  { type = "rotation", axis = [0.0, 1.0, 0.0], coordinate = "ry", range = [-3.0, 3.0] },
]

[[joints]]
name = "shoulder"
parent = "base"
child = "arm"
location_in_parent = [0.05, 0.3, 0.15]
orientation_in_parent = [0.0, 0.4, -0.1]
location_in_child = [0.0, 0.02, 0.0]
orientation_in_child = [0.2, 0.0, 0.1]
steps = [
  { type = "rotation", axis = [0.3, 1.0, 0.0], locked = 0.4 },
  { type = "translation", axis = [1.0, 0.0, 0.0], locked = 0.1 },
  { type = "translation", axis = [0.0, 1.0, 0.2], coordinate = "t1", range = [-0.5, 0.5] },
  { type = "rotation", axis = [1.0, 0.0, 1.0], locked = -0.7 },
  { type = "translation", axis = [0.0, 0.0, 1.0], coordinate = "t2", range = [-0.5, 0.5] },
  { type = "rotation", axis = [0.0, 0.0, 1.0], coordinate = "r1", range = [-3.0, 3.0] },
  { type = "rotation", axis = [0.0, 1.0, 1.0], coordinate = "r2", range = [-3.0, 3.0] },
  { type = "translation", axis = [1.0, 1.0, 0.0], locked = 0.05 },
  { type = "rotation", axis = [0.0, 1.0, 0.0], locked = 1.1 },
]

[[joints]]
name = "wrist"
parent = "arm"
child = "hand"
location_in_parent = [0.0, -0.4, 0.0]
steps = [
  { type = "translation", axis = [1.0, 0.0, 0.3], coordinate = "u1", range = [-0.2, 0.2] },
  { type = "translation", axis = [0.0, 1.0, 0.0], locked = -0.2 },
  { type = "translation", axis = [0.0, 0.0, 1.0], coordinate = "u2", range = [-0.2, 0.2] },
  { type = "rotation", axis = [1.0, 2.0, 0.0], coordinate = "s1", range = [-3.0, 3.0] },
  { type = "rotation", axis = [1.0, 0.0, 0.0], locked = 0.25 },
  { type = "rotation", axis = [0.0, 1.0, 1.0], coordinate = "s2", range = [-3.0, 3.0] },
]

[[joints]]
name = "grip"
parent = "hand"
child = "tool"
location_in_parent = [0.05, -0.08, 0.0]
orientation_in_parent = [0.3, 0.2, -0.4]
location_in_child = [-0.02, 0.0, 0.01]
steps = [{ type = "rotation", axis = [0.0, 0.0, 1.0], locked = 0.6 }]

[[points]]
name = "tip"
body = "tool"
location = [0.2, 0.0, 0.0]
radius = 0.01

[[points]]
name = "knuckle"
body = "hand"
location = [0.0, -0.1, 0.02]
"""

EXPORT_MODELS = {
    "mapping_cases": lambda: _core.model_from_toml(TRICKY_MODEL, "mapping_cases"),
    **{
        f"{subject}-{dimension}": (lambda s=subject, d=dimension: crutchgait.reference_model(s, d))
        for subject in ("female_160cm_60kg", "male_185cm_80kg")
        for dimension in ("2d", "2.5d", "3d")
    },
}


@pytest.mark.parametrize("name", sorted(EXPORT_MODELS))
def test_exported_joints_move_as_ours_in_opensim(name, tmp_path):
    ours = EXPORT_MODELS[name]()
    path = tmp_path / f"{name}.osim"
    ours.export_osim(str(path))
    model = osim.Model(str(path))
    state = model.initSystem()
    coordinates = model.getCoordinateSet()
    names = list(ours.coordinate_names)
    assert coordinates.getSize() == len(names)
    rng = np.random.default_rng(17)
    lower, upper = ours.bounds()
    lower, upper = np.maximum(lower, -3.0), np.minimum(upper, 3.0)
    for _ in range(6):
        q, qd = rng.uniform(lower, upper), rng.uniform(-2.0, 2.0, len(names))
        for i, coordinate in enumerate(names):
            coordinates.get(coordinate).setValue(state, q[i], False)
            coordinates.get(coordinate).setSpeedValue(state, qd[i])
        model.realizeVelocity(state)
        _assert_same_poses(model, state, ours, q, "random state")
        velocities = ours.point_velocities(q, qd)
        for marker in model.getMarkerSet():
            # OpenSim's velocities come from its mobilizer's own Jacobian, not from the positions.
            np.testing.assert_allclose(
                marker.getVelocityInGround(state).to_numpy(), velocities[marker.getName()], rtol=0, atol=1e-9
            )
        # Masses, centres of mass and inertias (about the com, body axes) as OpenSim reads them.
        kinetic = model.getMatterSubsystem().calcKineticEnergy(state)
        assert kinetic == pytest.approx(ours.kinetic_energy(q, qd), rel=1e-12)


JOINT_LOAD_TOLERANCE = 1e-8  # N, N m, m: OpenSim's JointReaction against joint_loads.sto, absolute ...
JOINT_LOAD_RELATIVE = 1e-12  # ... plus this share of the value (measured: 9e-13 N at most, loads to 674 N)


def _model_with_generalized_forces(folder):
    """model.osim with external_loads.xml and a CoordinateActuator on each pelvis coordinate too, so that
    every coordinate's generalized force can be applied (the pelvis's are the residuals)."""
    model, _ = _model_with_external_loads(folder)
    actuated = set(_actuators(model))
    for c in list(model.getCoordinateSet()):
        if c.getName() not in actuated:
            actuator = osim.CoordinateActuator(c.getName())
            actuator.setName(f"{c.getName()}_residual")
            actuator.setOptimalForce(1.0)
            model.addForce(actuator)
    return model


def _joint_reaction_analysis(model, loads: dict) -> osim.JointReaction:
    """OpenSim's JointReaction for every joint of joint_loads.sto, on the child, in the child's frame and in
    ground (the two blocks of our file)."""
    analysis = osim.JointReaction(model)
    analysis.setName("joint_reaction")
    joints, on, frames = osim.ArrayStr(), osim.ArrayStr(), osim.ArrayStr()
    for joint in loads:
        for frame in ("child", "ground"):
            joints.append(joint)
            on.append("child")
            frames.append(frame)
    analysis.setJointNames(joints)
    analysis.setOnBody(on)
    analysis.setInFrame(frames)
    model.addAnalysis(analysis)
    return analysis


def test_opensim_joint_reaction_reproduces_our_joint_loads(folder, tmp_path):
    """OpenSim's JointReaction analysis on the exported model with external_loads.xml, at the result's q and
    qdot, with every coordinate's generalized force of torques.sto applied through CoordinateActuators
    (inverse-dynamics torques and pelvis residuals, so that OpenSim's forward dynamics gives the result's
    qddot), reproduces joint_loads.sto: every joint, both frames, every column and row."""
    r = crutchgait.load_result(folder)
    assert r.joint_loads, "the folder has no joint_loads.sto"
    model = _model_with_generalized_forces(folder)
    analysis = _joint_reaction_analysis(model, r.joint_loads)
    state = model.initSystem()
    coordinates = list(model.getCoordinateSet())
    assert {j.getName() for j in model.getJointSet()} == set(r.joint_loads)  # every joint of the model
    speed_index = _speed_indices(model, state)
    forces = model.getForceSet()
    generalized = {f"{n}_actuator": v for n, v in r.torques_id.items()}
    generalized |= {f"{n}_residual": v for n, v in r.residuals.items()}
    actuators = {name: osim.CoordinateActuator.safeDownCast(forces.get(name)) for name in generalized}
    for actuator in actuators.values():
        actuator.overrideActuation(state, True)
    for k, t in enumerate(r.time):
        state.setTime(t)
        for c in coordinates:
            c.setValue(state, r.coordinates[c.getName()][k], False)
            c.setSpeedValue(state, r.speeds[c.getName()][k])
        for name, actuator in actuators.items():
            actuator.setOverrideActuation(state, float(generalized[name][k]))
        model.realizeAcceleration(state)
        udot = state.getUDot().to_numpy()
        for c in coordinates:  # the forces reproduce the result's motion
            theirs, ours = udot[speed_index[c.getName()]], r.accelerations[c.getName()][k]
            assert theirs == pytest.approx(ours, rel=1e-7, abs=1e-7), f"{c.getName()} qddot at t = {t}"
        if k == 0:
            analysis.begin(state)
        analysis.step(state, k)
    analysis.end(state)
    precision, g_format = osim.IO.GetPrecision(), osim.IO.GetGFormatForDoubleOutput()
    osim.IO.SetGFormatForDoubleOutput(False)
    osim.IO.SetPrecision(17)  # "%25.17lf" (OpenSim's default keeps 8 decimals)
    try:
        analysis.printResults("opensim", str(tmp_path), -1, ".sto")
    finally:
        osim.IO.SetPrecision(precision)
        osim.IO.SetGFormatForDoubleOutput(g_format)
    _, theirs_columns, theirs = read_storage(tmp_path / "opensim_joint_reaction_ReactionLoads.sto")
    _, our_columns, ours = read_storage(folder / "joint_loads.sto")
    assert theirs_columns == our_columns  # same names, same order
    np.testing.assert_allclose(theirs[:, 0], ours[:, 0], rtol=0, atol=1e-16)
    for j, name in enumerate(our_columns[1:], start=1):
        np.testing.assert_allclose(
            theirs[:, j], ours[:, j], rtol=JOINT_LOAD_RELATIVE, atol=JOINT_LOAD_TOLERANCE, err_msg=name
        )


def test_opensim_joint_reaction_includes_the_coordinate_actuators_torque(tmp_path):
    """The convention joint_loads.sto follows: a pendulum held still by a CoordinateActuator against gravity
    has, in OpenSim's JointReaction, the actuator's torque as the reaction moment about the pin axis and
    the weight as the force."""
    mass, arm, g = 2.0, 0.3, 9.80665
    model = osim.Model()
    model.setGravity(osim.Vec3(0, -g, 0))
    body = osim.Body("arm", mass, osim.Vec3(arm, 0, 0), osim.Inertia(0.01, 0.01, 0.01))
    model.addBody(body)
    origin = osim.Vec3(0)
    pin = osim.PinJoint("pin", model.getGround(), origin, origin, body, origin, origin)
    model.addJoint(pin)
    actuator = osim.CoordinateActuator(pin.get_coordinates(0).getName())
    actuator.setName("holding")
    model.addForce(actuator)
    analysis = _joint_reaction_analysis(model, {"pin": None})
    state = model.initSystem()
    holding = mass * g * arm
    actuator = osim.CoordinateActuator.safeDownCast(model.getForceSet().get("holding"))
    actuator.overrideActuation(state, True)
    actuator.setOverrideActuation(state, holding)
    model.realizeAcceleration(state)
    assert abs(state.getUDot().get(0)) < 1e-12  # held still
    analysis.begin(state)
    analysis.step(state, 0)
    analysis.end(state)
    analysis.printResults("pendulum", str(tmp_path), -1, ".sto")
    _, columns, data = read_storage(tmp_path / "pendulum_joint_reaction_ReactionLoads.sto")
    row = dict(zip(columns, data[0], strict=True))
    assert row["pin_on_arm_in_ground_mz"] == pytest.approx(holding, rel=1e-7)
    assert row["pin_on_arm_in_ground_fy"] == pytest.approx(mass * g, rel=1e-7)
