"""The reliability corpus: bad inputs of every kind a user gives (configurations, model files, MTG sets,
motion files, result folders, environment variables, command-line misuse), kept as data. Each case is
made in an empty folder (`make_case`) and run through its commands (`commands_of`); every command must
answer with exit code 2 and one line on stderr that names what is wrong, no traceback, before any solve,
and leave nothing behind that claims to be a result (`verdict`). tests/python/test_bad_inputs.py asserts
it; benchmarks/bench_bad_inputs.py counts it."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

# A run that is quick to build (none of these should get as far as solving: a bad one that did would
# still end within two iterations).
QUICK = "[mesh]\nintervals = 10\n[solver]\nmax_iterations = 2\n"
MODELS = Path(__file__).resolve().parents[2] / "models"
REFERENCE_MODEL = "female_160cm_60kg_2d.toml"
TIMEOUT_S = 60


class Fifo:
    """A named pipe: reading it would block forever."""


class Folder:
    """An (empty) directory where a file is expected."""


@dataclass(frozen=True)
class Link:
    """A symbolic link to `target` (a device, say)."""

    target: str


@dataclass(frozen=True)
class ReferenceModel:
    """The shipped reference model file with `old` replaced by `new` (once)."""

    old: str = ""
    new: str = ""


def _motion(first="5", unit="yes", header="endheader\n", columns="time\thip_flexion_r\n", rows=None):
    body = rows if rows is not None else f"0\t{first}\n1\t10\n"
    return f"walk\nversion=1\ninDegrees={unit}\n{header}{columns}{body}"


MOTION_GUESS = '[guess]\ntype = "motion"\nfile = "walk.mot"\n'
SOLUTION_GUESS = '[guess]\ntype = "solution"\nfile = "past"\n'
A_RESULT = '{"format_version": 1, "config": {}}'

# The commands a configuration case runs through: both command lines, checking and solving.
CONFIG_COMMANDS = (
    ("crutchgait", "check", "{config}"),
    ("crutchgait", "solve", "{config}", "--no-plots", "--no-animation"),
    ("crutchgait-solve", "--check", "{config}"),
    ("crutchgait-solve", "{config}"),
)


@dataclass(frozen=True)
class Case:
    """One bad input. `files` are made in the case's folder (text, bytes, Fifo(), Folder(), Link or
    ReferenceModel); `config` names the CONFIG argument; `commands` (default CONFIG_COMMANDS) are argument
    lists, "{config}" replaced by it; `fragments` must all be in the error line; `env` is added."""

    name: str
    kind: str
    files: dict = field(default_factory=dict)
    fragments: tuple = ()
    config: str = "run.toml"
    commands: tuple = CONFIG_COMMANDS
    env: dict = field(default_factory=dict)


def _config(name, text, *fragments, kind="configuration", files=None, env=None):
    """A case whose run.toml is QUICK followed by `text`."""
    return Case(name, kind, {"run.toml": QUICK + text, **(files or {})}, fragments, env=env or {})


def _model(name, text, *fragments, model=None):
    """A case whose model.file is subject.toml (`model`, default the reference model), `text` in [model]."""
    files = {"subject.toml": model if model is not None else ReferenceModel()}
    return _config(
        name, '[model]\nfile = "subject.toml"\n' + text, *fragments, kind="model file", files=files
    )


def _motion_case(name, motion, *fragments):
    return _config(name, MOTION_GUESS, "walk.mot", *fragments, kind="motion file", files={"walk.mot": motion})


def _cli(name, *commands, fragments=(), files=None):
    return Case(name, "command line", {"run.toml": QUICK, **(files or {})}, fragments, commands=commands)


CONFIGURATIONS = [
    _config("toml_syntax", "[gait\nspeed = 1\n", "TOML syntax error"),
    _config("unknown_section", "[gaits]\nspeed = 1\n", "gaits", "unknown"),
    _config("unknown_key", "[gait]\nsped = 1\n", "gait.sped", "unknown key"),
    _config("key_outside_table", "speed = 1.0\n", "solver.speed"),  # QUICK ends in [solver]
    _config("duplicate_key", "[gait]\nspeed = 1\nspeed = 2\n", "TOML syntax error"),
    _config("section_as_value", "[x]\n[model]\ndimension = { a = 1 }\n", "x"),
    _config("intervals_text", "[mesh]\nintervals = 'ten'\n", "TOML syntax error"),
    _config("intervals_zero", "", "mesh.intervals", files={"run.toml": "[mesh]\nintervals = 0\n"}),
    _config("intervals_negative", "", "mesh.intervals", files={"run.toml": "[mesh]\nintervals = -5\n"}),
    _config("intervals_float", "", "mesh.intervals", files={"run.toml": "[mesh]\nintervals = 10.5\n"}),
    _config("intervals_huge", "", "mesh.intervals", files={"run.toml": "[mesh]\nintervals = 99999999999\n"}),
    _config("intervals_too_few", "", "mesh.intervals", files={"run.toml": "[mesh]\nintervals = 1\n"}),
    _config("degree_zero", "", "mesh.degree", files={"run.toml": "[mesh]\ndegree = 0\n"}),
    _config("degree_huge", "", "mesh.degree", files={"run.toml": "[mesh]\ndegree = 1000\n"}),
    _config("speed_negative", "[gait]\nspeed = -1.0\n", "gait.speed"),
    _config("speed_nan", "[gait]\nspeed = nan\n", "gait.speed"),
    _config("speed_inf", "[gait]\nspeed = inf\n", "gait.speed"),
    _config("speed_text", '[gait]\nspeed = "fast"\n', "gait.speed"),
    _config("stride_unreachable", "[gait]\nstride = 5.0\n", "gait.stride"),
    _config("pattern_unknown", '[gait]\npattern = "hopping"\n', "gait.pattern", "hopping"),
    _config("side_unknown", '[gait]\ninjured_side = "middle"\n', "gait.injured_side", "middle"),
    _config("subject_unknown", '[model]\nsubject = "nobody"\n', "model.subject", "nobody"),
    _config("dimension_unknown", '[model]\ndimension = "4d"\n', "model.dimension", "4d"),
    _config("height_without_custom", "[model]\nheight = 1.8\n", "model.height", "custom"),
    _config("custom_without_height", '[model]\nsubject = "custom"\nmass = 70.0\n', "model.height"),
    _config("mass_negative", '[model]\nsubject = "custom"\nheight = 1.7\nmass = -70.0\n', "model.mass"),
    _config("mass_nan", '[model]\nsubject = "custom"\nheight = 1.7\nmass = nan\n', "model.mass"),
    _config("crutch_length_negative", "[model]\ncrutch_length = -1.0\n", "model.crutch_length"),
    _config("actuation_unknown", '[actuation]\ntype = "muscles"\n', "actuation.type", "muscles"),
    _config(
        "weight_bearing_inverted",
        '[weight_bearing]\nmode = "bounded"\ninjured_foot_min = 0.5\ninjured_foot_max = 0.2\n',
        "weight_bearing.injured_foot_min",
    ),
    _config("objective_weight_negative", "[objective]\neffort = -1.0\n", "objective.effort"),
    _config("objective_weight_above_maximum", "[objective]\neffort = 1e10\n", "objective.effort"),
    _config("tolerance_zero", "tolerance = 0.0\n", "solver.tolerance"),
    _config("max_iterations_negative", "max_iterations = -1\n", "max_iterations"),
    _config("linear_solver_unknown", 'linear_solver = "superlu"\n', "solver.linear_solver", "superlu"),
    _config("hessian_unknown", 'hessian = "bfgs"\n', "solver.hessian", "bfgs"),
    _config("continuation_unknown", 'continuation = "sometimes"\n', "solver.continuation"),
    _config("max_wall_time_negative", "max_wall_time = -1.0\n", "solver.max_wall_time"),
    _config("max_wall_time_nan", "max_wall_time = nan\n", "solver.max_wall_time"),
    _config("print_level_high", "print_level = 99\n", "solver.print_level"),
    _config("stop_file_exists", 'stop_file = "stop"\n', "solver.stop_file", files={"stop": ""}),
    _config("output_folder_empty", '[output]\nfolder = ""\n', "output.folder"),
    _config("output_folder_root", '[output]\nfolder = "/"\n', "output.folder"),
    _config(
        "output_folder_under_a_file",
        '[output]\nfolder = "a_file/run"\n',
        "output.folder",
        files={"a_file": "x"},
    ),
    _config("output_plots_text", '[output]\nplots = "yes"\n', "output.plots"),
    _config("guess_motion_without_file", '[guess]\ntype = "motion"\n', "guess.file"),
    _config("guess_file_with_parametric", '[guess]\nfile = "walk.mot"\n', "guess.file"),
    _config("guess_type_unknown", '[guess]\ntype = "random"\n', "guess.type"),
    _config(
        "weakness_unknown_name_with_torques",
        "[actuation.weakness]\nknee_extention_r = 0.5\n",
        "actuation.weakness.knee_extention_r",
        "knee_extension_r",
    ),
    _config("patient_file_missing", '[patient]\nfile = "patient.toml"\n', "patient.file", "patient.toml"),
    _config(
        "patient_file_foreign_key",
        '[patient]\nfile = "patient.toml"\n',
        "patient.toml",
        "solver.tolerance",
        "no patient key",
        files={"patient.toml": "[solver]\ntolerance = 1e-3\n"},
    ),
    _config(
        "patient_file_bad_value",
        '[patient]\nfile = "patient.toml"\n',
        "patient.toml",
        "weight_bearing.tolerated_load",
        files={"patient.toml": "[weight_bearing]\ntolerated_load = -1.0\n"},
    ),
    _config(
        "joint_max_torque_with_mtg",
        '[actuation]\ntype = "mtg"\n[actuation.joint_max_torque]\nknee_angle_r = 60.0\n',
        "actuation.joint_max_torque",
    ),
    _config(
        "joint_max_torque_unknown_coordinate",
        "[actuation.joint_max_torque]\nknee_r = 60.0\n",
        "actuation.joint_max_torque.knee_r",
    ),
    _config(
        "joint_max_torque_zero",
        "[actuation.joint_max_torque]\nknee_angle_r = 0.0\n",
        "actuation.joint_max_torque.knee_angle_r",
    ),
]

CONFIG_FILES = [
    Case("config_missing", "configuration file", {}, ("missing.toml",), config="missing.toml"),
    Case("config_empty_name", "configuration file", {}, (), config=""),
    Case(
        "config_is_a_folder_without_config",
        "configuration file",
        {"folder": Folder()},
        ("folder", "holds no config.toml"),
        config="folder",
    ),
    Case(
        "config_fifo", "configuration file", {"fifo.toml": Fifo()}, ("fifo.toml", "FIFO"), config="fifo.toml"
    ),
    Case("config_dev_zero", "configuration file", {}, ("/dev/zero", "device"), config="/dev/zero"),
    Case(
        "config_link_to_dev_zero",
        "configuration file",
        {"zero.toml": Link("/dev/zero")},
        ("zero.toml",),
        config="zero.toml",
    ),
    Case(
        "config_too_big",
        "configuration file",
        {"big.toml": "# " + "x" * (17 << 20) + "\n"},
        ("big.toml",),
        config="big.toml",
    ),
    Case(
        "config_binary",
        "configuration file",
        {"bin.toml": bytes(range(256)) * 4},
        ("bin.toml",),
        config="bin.toml",
    ),
    Case(
        "config_not_utf8",
        "configuration file",
        {"latin.toml": "[gait]\npattern = 'caf\xe9'\n".encode("latin-1")},
        ("latin.toml",),
        config="latin.toml",
    ),
    Case(
        "config_json_not_a_result",
        "configuration file",
        {"other.json": '{"some": "data"}', "config.toml": QUICK},
        ("other.json",),
        config="other.json",
    ),
    Case(
        "config_json_truncated",
        "configuration file",
        {"result.json": '{"format_version": 1, "conf'},
        ("result.json",),
        config="result.json",
    ),
    Case("config_json_missing", "configuration file", {}, ("gone.json",), config="gone.json"),
]

MODEL_FILES = [
    _config(
        "model_missing",
        '[model]\nfile = "missing_model.toml"\n',
        "missing_model.toml",
        "no such file",
        kind="model file",
    ),
    _config(
        "model_is_dev_zero", '[model]\nfile = "/dev/zero"\n', "/dev/zero", "is a device", kind="model file"
    ),
    _config("model_is_this_folder", '[model]\nfile = "."\n', "is a folder", kind="model file"),
    _model("model_empty", "", "subject.toml", model=""),
    _model("model_binary", "", "subject.toml", model=bytes(range(256)) * 8),
    _model("model_link_to_dev_zero", "", "subject.toml", "is a device", model=Link("/dev/zero")),
    _model("model_folder", "", "subject.toml", "is a folder", model=Folder()),
    _model("model_fifo", "", "subject.toml", model=Fifo()),
    _model("model_too_big", "", "subject.toml", model="# " + "x" * (17 << 20) + "\n"),
    _model("model_syntax", "", "subject.toml", model=ReferenceModel("[model]", "[model")),
    _model("model_negative_mass", "", "subject.toml", "mass", model=ReferenceModel("mass = ", "mass = -")),
    _model("model_nan_mass", "", "subject.toml", model=ReferenceModel("mass = 7.", "mass = nan #")),
    _model(
        "model_no_format_version",
        "",
        "subject.toml",
        "format_version",
        model=ReferenceModel("format_version = 1", ""),
    ),
    _model(
        "model_future_format",
        "",
        "subject.toml",
        "format_version",
        model=ReferenceModel("format_version = 1", "format_version = 2"),
    ),
    _model(
        "model_unknown_parent",
        "",
        "subject.toml",
        model=ReferenceModel('parent = "pelvis"', 'parent = "nowhere"'),
    ),
    _model(
        "model_not_positive_inertia",
        "",
        "subject.toml",
        "inertia",
        model=ReferenceModel("inertia = [", "inertia = [-1.0, "),
    ),
    _model("model_with_dimension", 'dimension = "3d"\n', "model.dimension", "model.file"),
    _model("model_with_default_dimension", 'dimension = "2d"\n', "model.dimension", "model.file"),
    _model("model_with_crutch_length", "crutch_length = 1.2\n", "model.crutch_length", "model.file"),
    _model("model_with_subject", 'subject = "male_185cm_80kg"\n', "model.subject", "model.file"),
    _model("model_with_mtg", '[actuation]\ntype = "mtg"\n', "actuation.mtg_set"),
]

MTG = [
    _config(
        "mtg_set_missing",
        '[actuation]\ntype = "mtg"\nmtg_set = "no_such_set"\n',
        "actuation.mtg_set",
        "no_such_set",
        kind="MTG set",
    ),
    _config(
        "mtg_set_empty", '[actuation]\ntype = "mtg"\nmtg_set = ""\n', "actuation.mtg_set", kind="MTG set"
    ),
    _config(
        "mtg_set_path",
        '[actuation]\ntype = "mtg"\nmtg_set = "../../etc/passwd"\n',
        "actuation.mtg_set",
        kind="MTG set",
    ),
    _config(
        "weakness_unknown_name",
        '[actuation]\ntype = "mtg"\n[actuation.weakness]\nelbow_flexion_x = 0.5\n',
        "elbow_flexion_x",
        kind="MTG set",
    ),
    _config(
        "weakness_zero",
        '[actuation]\ntype = "mtg"\n[actuation.weakness]\nknee_extension_r = 0.0\n',
        "knee_extension_r",
        kind="MTG set",
    ),
    _config(
        "weakness_negative",
        '[actuation]\ntype = "mtg"\n[actuation.weakness]\nknee_extension_r = -0.5\n',
        "knee_extension_r",
        kind="MTG set",
    ),
    _config(
        "weakness_text",
        '[actuation]\ntype = "mtg"\n[actuation.weakness]\nknee_extension_r = "half"\n',
        "knee_extension_r",
        kind="MTG set",
    ),
    _config(
        "models_dir_missing",
        '[actuation]\ntype = "mtg"\n',
        "CRUTCHGAIT_MODELS_DIR",
        kind="environment",
        env={"CRUTCHGAIT_MODELS_DIR": "/nonexistent/models"},
    ),
    _config(
        "models_dir_a_file",
        '[actuation]\ntype = "mtg"\n',
        "CRUTCHGAIT_MODELS_DIR",
        kind="environment",
        files={"not_a_dir": "x"},
        env={"CRUTCHGAIT_MODELS_DIR": "{folder}/not_a_dir"},
    ),
    _config(
        "models_dir_corrupt_set",
        '[actuation]\ntype = "mtg"\nmtg_set = "generic"\n',
        "generic.toml",
        kind="environment",
        files={"models/mtg/generic.toml": "[generators\n"},
        env={"CRUTCHGAIT_MODELS_DIR": "{folder}/models"},
    ),
]

MOTION_FILES = [
    _config("motion_missing", MOTION_GUESS, "walk.mot", kind="motion file"),
    _motion_case("motion_nan", _motion(first="nan"), "data row 1, column 'hip_flexion_r'", "nan"),
    _motion_case("motion_inf", _motion(first="inf"), "column 'hip_flexion_r'", "inf", "a finite number"),
    _motion_case("motion_huge", _motion(first="1e308"), "1e+308", "an angle within 360 degrees"),
    _motion_case("motion_trailing_text", _motion(first="26.08abc"), "line 6", "'26.08abc'", "a number"),
    _motion_case(
        "motion_degrees_in_radians_file", _motion(first="30", unit="no"), "inDegrees=no", "2 pi radians"
    ),
    _motion_case(
        "motion_unit_unknown", _motion(unit="maybe"), "inDegrees=maybe", "inDegrees=yes or inDegrees=no"
    ),
    _motion_case(
        "motion_no_endheader",
        _motion(header=""),
    ),
    _motion_case(
        "motion_unknown_column", _motion(columns="time\tno_such_coordinate\n"), "a column named after"
    ),
    _motion_case("motion_empty", ""),
    _motion_case("motion_binary", bytes(range(256)) * 8),
    _motion_case("motion_short_row", _motion(rows="0\t5\n1\n")),
    _motion_case("motion_time_backwards", _motion(rows="1\t5\n0\t10\n"), "time"),
    _motion_case("motion_no_rows", _motion(rows="")),
    _motion_case("motion_folder", Folder(), "is a folder"),
    _motion_case("motion_dev_zero", Link("/dev/zero"), "device"),
]

RESULT_FOLDERS = [
    _config("guess_folder_missing", SOLUTION_GUESS, "past", kind="result folder"),
    _config(
        "guess_motion_missing_elsewhere",
        '[guess]\ntype = "solution"\nfile = "no_result_here"\n',
        "no_result_here",
        kind="result folder",
    ),
    _config("guess_folder_empty", SOLUTION_GUESS, "past", kind="result folder", files={"past": Folder()}),
    _config(
        "guess_result_not_json",
        SOLUTION_GUESS,
        "past",
        kind="result folder",
        files={"past/result.json": "not json at all"},
    ),
    _config(
        "guess_result_truncated",
        SOLUTION_GUESS,
        "past",
        kind="result folder",
        files={"past/result.json": '{"format_version": 1, "tab'},
    ),
    _config(
        "guess_result_not_a_result",
        SOLUTION_GUESS,
        "past",
        kind="result folder",
        files={"past/result.json": "[1, 2, 3]"},
    ),
    _config(
        "guess_result_without_tables",
        SOLUTION_GUESS,
        "past",
        kind="result folder",
        files={"past/result.json": A_RESULT},
    ),
    Case(
        "rerun_folder_config_is_folder",
        "result folder",
        {"past/config.toml": Folder()},
        ("config.toml", "is a folder"),
        config="past",
    ),
    Case(
        "rerun_folder_config_corrupt",
        "result folder",
        {"past/config.toml": "[mesh\n", "past/result.json": A_RESULT},
        ("config.toml", "TOML syntax error"),
        config="past",
    ),
    Case(
        "rerun_json_config_missing",
        "result folder",
        {"past/result.json": A_RESULT},
        ("config.toml",),
        config="past/result.json",
    ),
    Case(
        "rerun_folder_config_bad_key",
        "result folder",
        {"past/config.toml": "[gait]\nsped = 1\n", "past/result.json": A_RESULT},
        ("gait.sped",),
        config="past",
    ),
]

IPOPT_OPTIONS = [
    _config(
        "ipopt_unknown_option",
        "[solver.ipopt]\nno_such_option = 1\n",
        "solver.ipopt.no_such_option",
        kind="Ipopt option",
    ),
    _config(
        "ipopt_wrong_type",
        "[solver.ipopt]\nmu_strategy = 5\n",
        "solver.ipopt.mu_strategy",
        "5",
        kind="Ipopt option",
    ),
    _config(
        "ipopt_bad_value",
        '[solver.ipopt]\nmu_strategy = "sometimes"\n',
        "solver.ipopt.mu_strategy",
        "sometimes",
        kind="Ipopt option",
    ),
    _config(
        "ipopt_out_of_range",
        "[solver.ipopt]\nbound_push = -1.0\n",
        "solver.ipopt.bound_push",
        kind="Ipopt option",
    ),
    _config(
        "ipopt_nan",
        "[solver.ipopt]\nmu_init = nan\n",
        "solver.ipopt.mu_init",
        "a finite number",
        kind="Ipopt option",
    ),
    _config(
        "ipopt_max_iter",
        "[solver.ipopt]\nmax_iter = 5\n",
        "solver.ipopt.max_iter",
        "solver.max_iterations",
        kind="Ipopt option",
    ),
    _config("ipopt_tol", "[solver.ipopt]\ntol = 1e-3\n", "solver.tolerance", kind="Ipopt option"),
    _config(
        "ipopt_linear_solver",
        '[solver.ipopt]\nlinear_solver = "mumps"\n',
        "solver.linear_solver",
        kind="Ipopt option",
    ),
    _config(
        "ipopt_max_wall_time",
        "[solver.ipopt]\nmax_wall_time = 10.0\n",
        "solver.ipopt.max_wall_time",
        kind="Ipopt option",
    ),
    _config("ipopt_not_a_table", "ipopt = 3\n", "solver.ipopt", kind="Ipopt option"),
    _config(
        "ipopt_array_value", "[solver.ipopt]\nmu_init = [1, 2]\n", "solver.ipopt.mu_init", kind="Ipopt option"
    ),
    _config(
        "ipopt_warm_start_without_solution",
        '[solver.ipopt]\nwarm_start_init_point = "yes"\n',
        "warm_start_init_point",
        kind="Ipopt option",
    ),
    _config(
        "linear_solver_hsl_missing",
        'linear_solver = "ma57"\n',
        "solver.linear_solver",
        "ma57",
        kind="Ipopt option",
    ),
    _config(
        "linear_solver_pardiso_missing",
        'linear_solver = "pardiso"\n',
        "solver.linear_solver",
        kind="Ipopt option",
    ),
]

_PY = "crutchgait"
_CPP = "crutchgait-solve"
COMMAND_LINE = [
    _cli("py_no_command", (_PY,)),
    _cli("py_unknown_command", (_PY, "frobnicate"), fragments=("frobnicate",)),
    _cli("py_solve_no_config", (_PY, "solve")),
    _cli("py_check_no_config", (_PY, "check")),
    _cli("py_check_two_configs", (_PY, "check", "run.toml", "run.toml")),
    _cli("py_solve_unknown_option", (_PY, "solve", "run.toml", "--bogus"), fragments=("--bogus",)),
    _cli("py_solve_output_empty", (_PY, "solve", "run.toml", "-o", "")),
    _cli("py_solve_output_root", (_PY, "solve", "run.toml", "-o", "/"), fragments=("filesystem root",)),
    _cli("py_solve_output_dot", (_PY, "solve", "run.toml", "-o", "."), fragments=("'.'",)),
    _cli(
        "py_solve_output_under_file",
        (_PY, "solve", "run.toml", "-o", "a_file/run"),
        fragments=("is a file",),
        files={"a_file": "x"},
    ),
    _cli(
        "py_solve_overwrite_a_file",
        (_PY, "solve", "run.toml", "-o", "a_file", "--overwrite"),
        fragments=("is a file",),
        files={"a_file": "x"},
    ),
    _cli(
        "py_solve_overwrite_foreign_folder",
        (_PY, "solve", "run.toml", "-o", "notes", "--overwrite"),
        fragments=("no result.json",),
        files={"notes/thesis.tex": "x"},
    ),
    _cli(
        "py_solve_stop_file_exists",
        (_PY, "solve", "run.toml", "--stop-file", "stop"),
        fragments=("stop",),
        files={"stop": ""},
    ),
    _cli("py_solve_output_missing_value", (_PY, "solve", "run.toml", "-o")),
    _cli("py_solve_toml_text_bad", (_PY, "solve", "speed = oops")),
    _cli("py_plot_missing", (_PY, "plot", "no_result"), fragments=("no_result",)),
    _cli("py_plot_not_a_result", (_PY, "plot", "folder"), fragments=("folder",), files={"folder/x.txt": "x"}),
    _cli(
        "py_animate_fps_zero",
        (_PY, "animate", "folder", "--fps", "0"),
        fragments=("--fps",),
        files={"folder/x.txt": "x"},
    ),
    _cli("py_animate_frames_text", (_PY, "animate", "folder", "--frames", "many"), fragments=("--frames",)),
    _cli("py_compare_labels", (_PY, "compare", "a", "b", "--labels", "x"), fragments=("--labels",)),
    _cli("py_diagnose_missing", (_PY, "diagnose", "no_result"), fragments=("no_result",)),
    _cli("py_info_missing_config", (_PY, "info", "missing.toml"), fragments=("missing.toml",)),
    _cli(
        "py_demo_output_a_file",
        (_PY, "demo", "-o", "a_file"),
        fragments=("is a file",),
        files={"a_file": "x"},
    ),
    _cli("cpp_no_arguments", (_CPP,)),
    _cli("cpp_check_no_config", (_CPP, "--check")),
    _cli("cpp_check_two_configs", (_CPP, "--check", "run.toml", "run.toml")),
    _cli("cpp_two_configs", (_CPP, "run.toml", "run.toml"), fragments=("more than one CONFIG",)),
    _cli("cpp_unknown_option", (_CPP, "run.toml", "--bogus"), fragments=("--bogus",)),
    _cli("cpp_output_missing_value", (_CPP, "run.toml", "-o"), fragments=("-o",)),
    _cli("cpp_output_empty", (_CPP, "run.toml", "-o", ""), fragments=("-o",)),
    _cli("cpp_output_root", (_CPP, "run.toml", "-o", "/"), fragments=("filesystem root",)),
    _cli("cpp_output_dot_dot", (_CPP, "run.toml", "-o", ".."), fragments=("'..'",)),
    _cli(
        "cpp_output_under_file",
        (_CPP, "run.toml", "-o", "a_file/run"),
        fragments=("is a file",),
        files={"a_file": "x"},
    ),
    _cli(
        "cpp_overwrite_foreign_folder",
        (_CPP, "run.toml", "-o", "notes", "--overwrite"),
        fragments=("no result.json",),
        files={"notes/thesis.tex": "x"},
    ),
    _cli("cpp_stop_file_missing_value", (_CPP, "run.toml", "--stop-file"), fragments=("--stop-file",)),
    _cli(
        "cpp_stop_file_exists",
        (_CPP, "run.toml", "--stop-file", "stop"),
        fragments=("stop",),
        files={"stop": ""},
    ),
    _cli("cpp_diagnose_nothing", (_CPP, "--diagnose"), fragments=("--diagnose",)),
    _cli("cpp_diagnose_missing", (_CPP, "--diagnose", "no_result"), fragments=("no_result",)),
    _cli("cpp_diagnose_unknown_option", (_CPP, "--diagnose", "run.toml", "--bogus"), fragments=("--bogus",)),
    _cli("cpp_reference_models_no_dir", (_CPP, "--write-reference-models")),
    _cli(
        "cpp_reference_models_under_file",
        (_CPP, "--write-reference-models", "a_file/models"),
        fragments=("a_file",),
        files={"a_file": "x"},
    ),
]

CORPUS: list[Case] = (
    CONFIGURATIONS
    + CONFIG_FILES
    + MODEL_FILES
    + MTG
    + MOTION_FILES
    + RESULT_FOLDERS
    + IPOPT_OPTIONS
    + COMMAND_LINE
)


def make_case(case: Case, folder: Path) -> None:
    """The case's files in `folder`."""
    for name, content in case.files.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, Fifo):
            os.mkfifo(path)
        elif isinstance(content, Folder):
            path.mkdir()
        elif isinstance(content, Link):
            path.symlink_to(content.target)
        elif isinstance(content, ReferenceModel):
            text = (MODELS / REFERENCE_MODEL).read_text()
            path.write_text(text.replace(content.old, content.new, 1) if content.old else text)
        elif isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)


def commands_of(case: Case, solve_program: Path) -> list[list[str]]:
    """The case's command lines, ready to run in its folder."""
    out = []
    for command in case.commands:
        program, *args = command
        head = (
            [sys.executable, "-m", "crutchgait"]
            if program == "crutchgait"
            else [str(Path(solve_program).resolve())]
        )
        out.append(head + [a.replace("{config}", case.config) for a in args])
    return out


def snapshot(folder: Path) -> dict[str, str]:
    """Every regular file under `folder` with the hash of its content."""
    out = {}
    for path in folder.rglob("*"):
        if path.is_file() and not path.is_symlink() and path.stat().st_size < (1 << 20):
            out[path.relative_to(folder).as_posix()] = hashlib.sha1(path.read_bytes()).hexdigest()
    return out


@dataclass
class Outcome:
    command: list[str]
    returncode: int | None  # None: it did not end within TIMEOUT_S
    stdout: str
    stderr: str
    seconds: float


def run_command(command: list[str], case: Case, folder: Path) -> Outcome:
    env = {**os.environ, **{k: v.replace("{folder}", str(folder)) for k, v in case.env.items()}}
    start = time.monotonic()
    try:
        p = subprocess.run(
            command,
            cwd=folder,
            env=env,
            capture_output=True,
            text=True,
            errors="replace",
            timeout=TIMEOUT_S,
            stdin=subprocess.DEVNULL,
        )
        return Outcome(command, p.returncode, p.stdout, p.stderr, time.monotonic() - start)
    except subprocess.TimeoutExpired as e:
        return Outcome(command, None, str(e.stdout or ""), str(e.stderr or ""), time.monotonic() - start)


def verdict(outcome: Outcome, case: Case, before: dict[str, str], after: dict[str, str]) -> list[str]:
    """What is wrong with how a command answered a bad input ([] = a clear error): 'hang', 'traceback',
    'ran' (it did not refuse the input), 'exit N', 'lines N' (not one line on stderr), 'unnamed' (the line
    misses a fragment), 'solved' (it got as far as the solver), 'data lost' (a file of the case changed or
    went) or 'result left' (a result.json that was not there before)."""
    if outcome.returncode is None:
        return ["hang"]
    problems = []
    if "Traceback" in outcome.stderr:
        problems.append("traceback")
    if outcome.returncode in (0, 3):
        problems.append("ran")
    elif outcome.returncode != 2:
        problems.append(f"exit {outcome.returncode}")
    lines = outcome.stderr.strip().splitlines()
    if len(lines) != 1:
        problems.append(f"lines {len(lines)}")
    elif any(f not in lines[0] for f in case.fragments):
        problems.append("unnamed")
    if "iter    objective" in outcome.stdout:
        problems.append("solved")
    if any(after.get(name) != digest for name, digest in before.items()):
        problems.append("data lost")
    if any(name.endswith("result.json") for name in set(after) - set(before)):
        problems.append("result left")
    return problems


@dataclass
class Answer:
    """How one command answered a case: its outcome and what is wrong with it ([] = a clear error)."""

    outcome: Outcome
    problems: list[str]


def run_case(case: Case, solve_program: Path, root: Path, workers: int = 1) -> list[Answer]:
    """Every command of `case`, each in its own new folder under `root` made as the case says, `workers`
    of them at a time."""

    def answer(k_command):
        k, command = k_command
        folder = root / f"command{k}"
        folder.mkdir(parents=True)
        make_case(case, folder)
        before = snapshot(folder)
        outcome = run_command(command, case, folder)
        return Answer(outcome, verdict(outcome, case, before, snapshot(folder)))

    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(answer, enumerate(commands_of(case, solve_program))))
