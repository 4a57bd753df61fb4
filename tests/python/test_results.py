"""Result folders: C++ writes (a synthetic GaitResult), Python reads the same arrays; format-version policy;
configuration parsing and errors through the one C++ validator."""

import json

import crutchgait
import crutchgait_test_support as fixtures
import numpy as np
import pytest


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    folder = tmp_path_factory.mktemp("result")
    arrays = fixtures.write_synthetic_result(str(folder), mtg=True)
    return folder, arrays


def test_round_trip_same_arrays(written):
    folder, a = written
    r = crutchgait.load_result(folder)
    np.testing.assert_allclose(r.time, a["time"], rtol=0, atol=1e-12)
    for field in (
        "coordinates",
        "speeds",
        "accelerations",
        "torques_id",
        "torques_actuator",
        "residuals",
        "activations",
        "mtg_components",
    ):
        ours, theirs = getattr(r, field), a[field]
        assert list(ours) == list(theirs), field
        for name in theirs:
            np.testing.assert_allclose(
                ours[name], theirs[name], rtol=1e-12, atol=1e-9, err_msg=f"{field} {name}"
            )
    assert set(r.grf) == set(a["grf"])
    for contact, g in a["grf"].items():
        for key in ("force", "point", "torque"):
            assert r.grf[contact][key].shape == (len(r.time), 3)
            np.testing.assert_allclose(r.grf[contact][key], g[key], rtol=1e-12, atol=1e-9)
        np.testing.assert_array_equal(r.cop[contact], r.grf[contact]["point"])
    assert r.body_weight_n == pytest.approx(a["body_weight_n"], rel=1e-15)
    assert r.objective == pytest.approx(a["objective"], rel=1e-15)


def test_joint_loads_read_by_joint_with_peaks_and_the_root_joint_carrying_the_residuals(written):
    folder, _ = written
    r = crutchgait.load_result(folder)
    _, columns, data = crutchgait.results.read_storage(folder / "joint_loads.sto")
    model = r.model()
    assert set(r.joint_loads) == {b["joint"] for b in model.bodies}  # every joint
    assert len(columns) == 1 + 18 * len(r.joint_loads)
    shoulder = r.joint_loads["shoulder_r"]
    assert shoulder["child"] == "humerus_r"
    column = columns.index("shoulder_r_on_humerus_r_in_humerus_r_my")
    np.testing.assert_array_equal(shoulder["in_child"]["moment"][:, 1], data[:, column])
    for load in r.joint_loads.values():
        ground, child = load["in_ground"], load["in_child"]
        for quantity in ("force", "moment"):  # one load, two frames: the same magnitude
            np.testing.assert_allclose(
                np.linalg.norm(ground[quantity], axis=1),
                np.linalg.norm(child[quantity], axis=1),
                rtol=1e-12,
                atol=1e-9,
            )
        assert np.ptp(child["point"], axis=0).max() == 0.0  # the joint centre is fixed in the child
    # The pelvis translations run along the ground's axes: the root joint's force is their residuals.
    root = r.joint_loads["ground_pelvis"]["in_ground"]["force"]
    for a, axis in enumerate("xyz"):
        if f"pelvis_t{axis}" in r.residuals:
            np.testing.assert_allclose(root[:, a], r.residuals[f"pelvis_t{axis}"], rtol=1e-12, atol=1e-9)
    # The 2D hinges turn about the child's z axis: there the moment is the joint's inverse-dynamics torque
    # (the actuator's torque is part of the joint's load). The shoulder's child frame is turned by its
    # fixed adduction, so its z axis is not the hinge's.
    hinges = {
        "back": "lumbar_extension",
        "hip_r": "hip_flexion_r",
        "knee_l": "knee_angle_l",
        "ankle_r": "ankle_angle_r",
        "mtp_l": "mtp_angle_l",
        "elbow_r": "elbow_flex_r",
    }
    for joint, coordinate in hinges.items():
        moment = r.joint_loads[joint]["in_child"]["moment"][:, 2]
        np.testing.assert_allclose(moment, r.torques_id[coordinate], rtol=1e-12, atol=1e-9, err_msg=joint)
    peak = r.joint_load_peaks["knee_r"]
    force = np.linalg.norm(r.joint_loads["knee_r"]["in_ground"]["force"], axis=1)
    assert peak["force_bw"] == pytest.approx(force.max() / r.body_weight_n, rel=1e-12)
    assert peak["force_gait_cycle_percent"] == pytest.approx(r.gait_cycle_percent[np.argmax(force)])
    moment = np.linalg.norm(r.joint_loads["knee_r"]["in_ground"]["moment"], axis=1)
    assert peak["moment_bw_height"] == pytest.approx(
        moment.max() / (r.body_weight_n * r.body_height_m), rel=1e-12
    )
    assert r.body_height_m == 1.60  # the reference woman


def test_coordinates_are_radians_although_the_mot_is_in_degrees(written):
    folder, a = written
    r = crutchgait.load_result(folder)
    header, columns, data = crutchgait.results.read_storage(folder / "coordinates.mot")
    assert header["inDegrees"] == "yes"
    knee = columns.index("knee_angle_r")
    np.testing.assert_allclose(np.radians(data[:, knee]), r.coordinates["knee_angle_r"], rtol=1e-14)
    np.testing.assert_array_equal(data[:, columns.index("pelvis_ty")], r.coordinates["pelvis_ty"])


def test_metadata_and_cycle(written):
    folder, _ = written
    r = crutchgait.load_result(folder)
    assert r.success is True
    assert r.status == "optimal"
    assert r.metadata["format_version"] == crutchgait.results.SUPPORTED_FORMAT_VERSION
    assert r.gait_cycle_percent[0] == 0.0 and r.gait_cycle_percent[-1] == pytest.approx(100.0)
    assert np.all(np.diff(r.gait_cycle_percent) > 0)
    assert "[model]" in r.config_text
    assert r.config().actuation.type == "mtg"
    assert r.model().nq == len(r.coordinates)
    assert r.contact_label("foot_r") == "right foot (injured)"
    assert r.contact_label("crutch_l") == "left crutch"
    h = r.history
    assert len(h["iteration"]) == r.iterations + 1
    assert h["restoration"].sum() >= 1
    # mean vertical GRF over the cycle = system weight (periodic motion), as result.json says too
    fy = sum(g["force"][:, 1] for g in r.grf.values())
    mean = np.trapezoid(fy, r.time) / r.duration
    assert mean / r.system_weight_n == pytest.approx(r.metadata["mean_grf"]["vertical_sw"], rel=1e-9)


def test_future_format_version_is_refused_with_a_clear_error(written, tmp_path):
    folder, _ = written
    meta = json.loads((folder / "result.json").read_text())
    for f in folder.iterdir():
        if f.is_file():
            (tmp_path / f.name).write_bytes(f.read_bytes())
    meta["format_version"] = crutchgait.results.SUPPORTED_FORMAT_VERSION + 1
    (tmp_path / "result.json").write_text(json.dumps(meta))
    with pytest.raises(crutchgait.ResultError, match="newer crutchgait.*upgrade"):
        crutchgait.load_result(tmp_path)
    del meta["format_version"]
    (tmp_path / "result.json").write_text(json.dumps(meta))
    with pytest.raises(crutchgait.ResultError, match="format_version"):
        crutchgait.load_result(tmp_path)


def test_not_a_result_folder(tmp_path):
    with pytest.raises(crutchgait.ResultError, match="no such result folder"):
        crutchgait.load_result(tmp_path / "missing")
    with pytest.raises(crutchgait.ResultError, match="no result.json"):
        crutchgait.load_result(tmp_path)


def test_failed_torque_driven_result_loads(tmp_path):
    fixtures.write_synthetic_result(str(tmp_path), success=False)
    r = crutchgait.load_result(tmp_path)
    assert r.success is False
    assert r.status == "maximum iterations"
    assert r.activations == {}


def test_config_parse_load_and_changes(tmp_path):
    c = crutchgait.parse_config('[gait]\npattern = "three-point"\nstride = 0.8\n')
    assert c.gait.pattern == "three-point"
    assert c.gait.stride == 0.8
    assert c["mesh.intervals"] == 50  # defaults filled in
    path = tmp_path / "run.toml"
    c.save(path)
    again = crutchgait.load_config(path)
    assert again.to_toml() == c.to_toml()
    changed = c.with_changes({"gait.stride": 1.1, "solver.ipopt": {"mu_init": 0.01}})
    assert changed.gait.stride == 1.1 and changed.solver.ipopt == {"mu_init": 0.01}
    assert c.gait.stride == 0.8
    assert "three-point" in c.summary()


def test_config_errors_name_key_and_expectation(tmp_path):
    with pytest.raises(
        crutchgait.ConfigError, match=r"gait\.strid: unknown key \(did you mean 'gait\.stride'"
    ):
        crutchgait.parse_config("[gait]\nstrid = 1.0\n")
    with pytest.raises(ValueError, match="gait.stride"):
        crutchgait.parse_config('[gait]\nstride = "long"\n')
    with pytest.raises(crutchgait.ConfigError, match="missing.toml"):
        crutchgait.load_config(tmp_path / "missing.toml")
    with pytest.raises(crutchgait.ConfigError, match="solver.nope"):
        crutchgait.default_config().with_changes({"solver.nope": 1})


def test_config_schema_covers_every_key():
    schema = crutchgait.config_schema()
    paths = {k["path"] for k in schema}
    data = crutchgait.default_config().as_dict()
    assert paths == {f"{s}.{k}" for s, keys in data.items() for k in keys}
    assert all(k["doc"] and k["type"] for k in schema)


def test_user_errors_are_one_value_error_with_file_key_value_expected(tmp_path):
    assert crutchgait.ConfigError is crutchgait.UserError and issubclass(crutchgait.UserError, ValueError)
    with pytest.raises(crutchgait.UserError) as config_error:
        crutchgait.parse_config("[gait]\nspeed = 0.0\n", "run.toml")
    e = config_error.value
    assert (e.file, e.key, e.value, e.expected) == (
        "run.toml",
        "gait.speed",
        "0.0",
        "a number in [0.05, 3.0]",
    )
    assert str(e) == "run.toml: gait.speed: value 0.0: expected a number in [0.05, 3.0]"
    with pytest.raises(crutchgait.UserError) as model_error:
        crutchgait.load_model(tmp_path / "missing.toml")
    assert (model_error.value.file, model_error.value.key) == (str(tmp_path / "missing.toml"), "")
    with pytest.raises(crutchgait.UserError) as subject_error:
        crutchgait.reference_model("giant", "2d")
    assert (subject_error.value.key, subject_error.value.value) == ("subject", "'giant'")
