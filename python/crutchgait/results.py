"""Reading a result folder (docs/results.md) with numpy alone: trajectories by name in SI units (radians),
GRF per contact, and result.json as metadata."""

from __future__ import annotations

import functools
import json
import warnings
from pathlib import Path

import numpy as np

#: The newest result-folder layout this version reads (result.json "format_version").
SUPPORTED_FORMAT_VERSION = 2

_UNIT_TO_SI = {"deg": np.pi / 180.0}


class ResultError(ValueError):
    """A folder that is not a readable crutchgait result (missing files, unknown format version)."""


def read_storage(path: str | Path) -> tuple[dict[str, str], list[str], np.ndarray]:
    """An OpenSim version-1 .sto/.mot file: (header key=value pairs incl. 'name', column names, rows)."""
    path = Path(path)
    with path.open() as f:
        header = {"name": f.readline().strip()}
        for line in f:
            line = line.strip()
            if line == "endheader":
                break
            key, sep, value = line.partition("=")
            if sep:
                header[key] = value
        else:
            raise ResultError(f"{path}: no 'endheader' line: not an OpenSim storage file")
        columns = f.readline().rstrip("\n").split("\t")
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # a table without rows is handled below, not warned of
                data = np.loadtxt(f, delimiter="\t", ndmin=2)
        except ValueError as e:
            raise ResultError(
                f"{path}: rows that are not {len(columns)} tab-separated numbers ({e})"
            ) from None
    if data.size == 0:
        data = np.zeros((0, len(columns)))
    if data.shape[1] != len(columns):
        raise ResultError(f"{path}: {data.shape[1]} values per row but {len(columns)} column names")
    return header, columns, data


def _strip(name: str, suffix: str) -> str | None:
    return name[: -len(suffix)] if name.endswith(suffix) else None


class Result:
    """A crutch-gait result folder. Arrays are sampled at `time` [s]; angles in rad, lengths in m, forces in
    N, moments in N m; `grf[contact]` holds 'force', 'point' (centre of pressure / tip) and 'torque' as
    (N, 3) world arrays (x forward, y up, z right); `body_loads[body]` the same per body the contact forces
    act on (a foot's calcn and toes separately), as external_loads.xml applies them; `joint_loads[joint]`
    the load each joint applies to its child body (joint_loads.sto, docs/results.md); `torques_actuator`
    includes the passive joint torques, which `torques_passive` gives alone. `states` (at `state_time`) and
    `controls` (at `control_time`, the collocation points) are the OCP's variables by name, in SI units."""

    def __init__(self, folder: str | Path):
        self.path = Path(folder)
        meta_file = self.path / "result.json"
        if not self.path.is_dir():
            raise ResultError(f"{self.path}: no such result folder")
        if not meta_file.is_file():
            raise ResultError(f"{self.path}: not a crutchgait result folder (no result.json)")
        try:
            self.metadata: dict = json.loads(meta_file.read_text())
        except json.JSONDecodeError as e:
            raise ResultError(f"{meta_file}: not valid JSON ({e})") from None
        version = self.metadata.get("format_version")
        if not isinstance(version, int):
            raise ResultError(f"{meta_file}: no integer 'format_version': not a crutchgait result")
        if version > SUPPORTED_FORMAT_VERSION:
            raise ResultError(
                f"{meta_file}: format_version {version} comes from a newer crutchgait; this version reads "
                f"format_version <= {SUPPORTED_FORMAT_VERSION}: upgrade crutchgait to load it"
            )
        self.format_version = version
        self.time, self.coordinates = self._table("coordinates.mot")
        self.speeds = self._table("speeds.sto", required=False)[1]
        self.accelerations = self._table("accelerations.sto", required=False)[1]
        torques = self._table("torques.sto")[1]
        self.torques_id = self._suffixed(torques, "_id")
        self.torques_actuator = self._suffixed(torques, "_actuator")
        self.torques_passive = self._suffixed(torques, "_passive")
        self.residuals = self._suffixed(torques, "_residual")
        self.state_time, self.states = self._table("states.sto", required=False)
        self.control_time, self.controls = self._table("controls.sto", required=False)
        self.activations = self._table("activations.sto", required=False)[1]
        self.mtg_components = self._table("mtg_components.sto", required=False)[1]
        self.contacts: list[dict] = list(self.metadata.get("contacts", []))
        self.grf = self._grf()
        self.body_loads = self._body_loads()
        self.joint_loads = self._joint_loads()
        config_file = self.path / "config.toml"
        self.config_text = config_file.read_text() if config_file.is_file() else ""

    # --- reading -----------------------------------------------------------------------------------------
    def _table(self, file: str, required: bool = True) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        path = self.path / file
        if not path.is_file():
            if required:
                raise ResultError(f"{self.path}: missing {file}")
            return np.zeros(0), {}
        _, columns, data = read_storage(path)
        units = self.metadata.get("tables", {}).get(file, {}).get("units", [""] * len(columns))
        if len(units) != len(columns):
            raise ResultError(f"{path}: {len(columns)} columns but result.json lists {len(units)} units")
        values = {
            name: data[:, i] * _UNIT_TO_SI.get(unit, 1.0)
            for i, (name, unit) in enumerate(zip(columns, units, strict=True))
            if i > 0
        }
        return data[:, 0], values

    @staticmethod
    def _suffixed(table: dict[str, np.ndarray], suffix: str) -> dict[str, np.ndarray]:
        out = {}
        for name, values in table.items():
            base = _strip(name, suffix)
            if base is not None:
                out[base] = values
        return out

    def _wrenches(self, file: str, names: list[str]) -> dict[str, dict[str, np.ndarray]]:
        """force, point and torque (samples x 3) of every name from a table in external-loads layout."""
        time, columns = self._table(file)
        if len(time) != len(self.time) or not np.array_equal(time, self.time):
            raise ResultError(f"{self.path}: {file} and coordinates.mot have different time columns")
        names = names or sorted({n[: -len("_force_vx")] for n in columns if n.endswith("_force_vx")})
        out = {}
        for name in names:
            try:
                out[name] = {
                    "force": np.column_stack([columns[f"{name}_force_v{a}"] for a in "xyz"]),
                    "point": np.column_stack([columns[f"{name}_force_p{a}"] for a in "xyz"]),
                    "torque": np.column_stack([columns[f"{name}_torque_{a}"] for a in "xyz"]),
                }
            except KeyError as e:
                raise ResultError(f"{self.path}/{file}: '{name}' lacks column {e}") from None
        return out

    def _grf(self) -> dict[str, dict[str, np.ndarray]]:
        return self._wrenches("grf.mot", [c["name"] for c in self.contacts])

    def _body_loads(self) -> dict[str, dict[str, np.ndarray]]:
        if not (self.path / "external_loads.mot").is_file():
            return {}
        bodies = [b for c in self.contacts for b in c.get("bodies", [])]
        return self._wrenches("external_loads.mot", bodies)

    def _joint_loads(self) -> dict[str, dict]:
        """joint_loads.sto by joint: its child body, and 'in_ground' / 'in_child' each with 'force',
        'moment' (about the joint centre) and 'point' (that centre) as (N, 3) arrays."""
        _, columns = self._table("joint_loads.sto", required=False)
        out: dict[str, dict] = {}
        for name in columns:
            prefix = _strip(name, "_in_ground_fx")
            if prefix is None:
                continue
            joint, _, child = prefix.partition("_on_")
            frames = {}
            for key, frame in (("in_ground", "ground"), ("in_child", child)):
                stem = f"{prefix}_in_{frame}_"
                try:
                    frames[key] = {
                        quantity: np.column_stack([columns[f"{stem}{quantity[0]}{a}"] for a in "xyz"])
                        for quantity in ("force", "moment", "point")
                    }
                except KeyError as e:
                    raise ResultError(f"{self.path}/joint_loads.sto: '{joint}' lacks column {e}") from None
            out[joint] = {"child": child, **frames}
        return out

    # --- metadata ----------------------------------------------------------------------------------------
    @property
    def success(self) -> bool:
        return bool(self.metadata["success"])

    @property
    def status(self) -> str:
        return str(self.metadata["status"])

    @property
    def iterations(self) -> int:
        return int(self.metadata["iterations"])

    @property
    def stages(self) -> list[dict]:
        """Every solve of the run in order: the direct solve, then a continuation's neighbour and steps (name,
        speed, stride, weight-bearing limits, iterations, status, success, warm start)."""
        return list(self.metadata.get("stages", []))

    @property
    def mesh_error(self) -> dict | None:
        """The mesh error estimate: each interval integrated with the model's forward dynamics and contact
        laws under the solution's controls and compared with the collocation states (`max_relative_error`,
        `worst_interval`, `worst_state`, and per interval `t_start_s`, `t_end_s`, `relative_error`, `state`,
        `absolute_error`); None when the run has none (e.g. results written before it existed)."""
        return self.metadata.get("mesh_error")

    def replay(self) -> dict:
        """Forward-simulate this solution with the model's forward dynamics and contact laws under its
        controls (rebuilt from the folder's `config.toml` and `nlp_iterate.csv`): `intervals`, each interval
        from its own collocation state (the mesh error); and over the whole cycle from the initial state
        alone, `q` and `qd` at the state nodes `time` beside the solution's `q_solution`, per coordinate its
        largest `drift` (rad or m) and `departure_time_s` (first time beyond 1° or 1 cm; NaN if never),
        `failure` if the integration stopped early. An open-loop gait is unstable: the drift grows."""
        from . import _core

        return _core.replay(str(self.path))

    def physics(self):
        """The physics of this result's problem at any state (`_core.GaitPhysics`): `contact_forces(q, qd)`
        per contact (rows in `contact_names` order, N, ground axes) and `state_derivative(x, u)` with the
        forward dynamics under them (`state_names`, `control_names` as in states.sto / controls.sto, SI
        units: radians, not the tables' degrees)."""
        from . import _core

        return _core.GaitPhysics.of_folder(str(self.path))

    @property
    def weight_bearing(self) -> dict[str, dict]:
        """Per contact (foot_r, crutch_l, ...): its `role`, `peak_bw`, `mean_stance_bw` (mean vertical force
        while its load exceeds 0.05 BW), `stance_percent`, `impulse_bw_s` and `impulse_share` (of all
        contacts' vertical impulse); empty for results written before it existed."""
        return {k: dict(v) for k, v in self.metadata.get("weight_bearing", {}).items()}

    @property
    def objective(self) -> float:
        return float(self.metadata["objective"])

    @property
    def objective_terms(self) -> dict[str, float]:
        return dict(self.metadata.get("objective_terms", {}))

    @property
    def physics_checks(self) -> dict[str, dict]:
        """The physics checks of the solution by name (value, limit, unit, passed, meaning); empty for results
        written before they existed."""
        return {c["name"]: c for c in self.metadata.get("physics_checks", [])}

    @property
    def joint_load_peaks(self) -> dict[str, dict]:
        """Per joint the peak resultant force (`force_n`, `force_bw`, `force_gait_cycle_percent`) and moment
        (`moment_nm`, `moment_bw_height`, `moment_gait_cycle_percent`) of joint_loads.sto, as result.json
        lists them (BW = body weight, height = body height); empty for results without joint loads."""
        return dict(self.metadata.get("joint_loads", {}).get("peaks", {}))

    @property
    def body_height_m(self) -> float | None:
        """The subject's body height [m]; None when unknown (a run on a model file)."""
        return self.metadata.get("joint_loads", {}).get("body_height_m")

    @property
    def body_weight_n(self) -> float:
        return float(self.metadata["body_weight_n"])

    @property
    def system_weight_n(self) -> float:
        return float(self.metadata["system_weight_n"])

    @functools.cached_property
    def body_mass_kg(self) -> float:
        """Body mass without the crutches [kg]: the body weight over the model's gravity."""
        return self.body_weight_n / float(np.linalg.norm(self.model().gravity))

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0]) if len(self.time) else 0.0

    @property
    def gait_cycle_percent(self) -> np.ndarray:
        """Time as percent of the cycle, 0 at the first sample and 100 at the last."""
        return self.cycle_percent(self.time)

    @property
    def cop(self) -> dict[str, np.ndarray]:
        """Centre of pressure (feet) or tip contact point (crutches) per contact, (N, 3) [m]."""
        return {name: g["point"] for name, g in self.grf.items()}

    @property
    def history(self) -> dict[str, np.ndarray]:
        """The iteration history as arrays by key (iteration, objective, inf_pr, inf_du, mu, ...)."""
        rows = self.metadata.get("history", [])
        if not rows:
            return {}
        return {
            key: np.array([np.nan if r[key] is None else r[key] for r in rows], dtype=float)
            for key in rows[0]
        }

    def contact_label(self, name: str) -> str:
        """'right foot (injured)', 'left crutch', ... for legends."""
        for c in self.contacts:
            if c["name"] == name:
                role = f" ({c['role']})" if c.get("kind") == "foot" and c.get("role") else ""
                return f"{c['side']} {c['kind']}{role}"
        return name

    def contact_info(self, name: str) -> dict:
        for c in self.contacts:
            if c["name"] == name:
                return c
        return {"name": name, "kind": "crutch" if "crutch" in name else "foot", "side": "", "role": ""}

    def model(self):
        """The simulated model (from model.toml)."""
        from .models import load_model

        return load_model(self.path / "model.toml")

    def config(self):
        """The configuration as run (a validated Config; re-runs the same simulation)."""
        from .config import load_config

        return load_config(self.path / "config.toml")

    def unit(self, file: str, column: str) -> str:
        """The unit of a table column as result.json lists it ('' when unknown or dimensionless)."""
        table = self.metadata.get("tables", {}).get(file, {})
        units = dict(zip(table.get("columns", []), table.get("units", []), strict=False))
        return units.get(column, "")

    def cycle_percent(self, time) -> np.ndarray:
        """Times of the result as percent of its cycle."""
        if self.duration <= 0:
            return np.zeros_like(np.asarray(time, dtype=float))
        return 100.0 * (np.asarray(time, dtype=float) - self.time[0]) / self.duration

    def configuration_matrix(self, coordinate_names) -> np.ndarray:
        """Coordinates as an (N, nq) array in the given order (e.g. model.coordinate_names)."""
        return np.column_stack([self.coordinates[n] for n in coordinate_names])

    def __repr__(self) -> str:
        return (
            f"<crutchgait.Result {self.path}: {self.status}, {self.iterations} iterations, "
            f"objective {self.objective:.6g}, {len(self.time)} samples>"
        )


def load_result(folder: str | Path) -> Result:
    """Read a result folder written by crutchgait (C++ or Python)."""
    return Result(folder)
