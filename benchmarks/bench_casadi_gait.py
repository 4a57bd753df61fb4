"""Benchmark: the default 2D swing-through problem solved by crutchgait and by CasADi (not a test).

`crutchgait-nlp-export` writes the transcribed NLP exactly as crutchgait-solve hands it to Ipopt: every node
function as its CppAD tape (a CppAD JSON AD graph), which variables and data each node takes, the linear
assembly of constraints and objective, bounds, start point, scaling and Ipopt options. This script rebuilds
that NLP in CasADi (SX expressions from the graphs, CasADi's own exact Jacobian and Hessian), checks that
objective and constraints agree with ours at the start point, solves it with CasADi's Ipopt under the same
options (the scaling applied as the same change of variables), solves the same configuration with
crutchgait-solve in the same run, and prints both and the time ratio.

CasADi (with its bundled Ipopt) comes from scripts/requirements-bench.txt.
Run: python benchmarks/bench_casadi_gait.py [CONFIG.toml]   (default: examples/swing_through_2d.toml)
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def program(name: str) -> str:
    """A program of $CRUTCHGAIT_BIN_DIR, of the build (build/pip) or of the installed package."""
    for candidate in (Path(os.environ.get("CRUTCHGAIT_BIN_DIR", ROOT / "build" / "pip")) / name,):
        if candidate.is_file():
            return str(candidate)
    found = shutil.which(name) or shutil.which(name, path=str(Path(sys.executable).parent))
    if not found:
        sys.exit(f"bench_casadi_gait: {name} not found (build the project: bash scripts/bootstrap.sh build)")
    return found


def graph_function(casadi, graph: dict, name: str):
    """A CasADi Function f(z, dynamic) from a CppAD JSON AD graph (node 1.. = dynamic parameters,
    independent variables, constants, then one node per operator result)."""
    nd, nv = graph["n_dynamic_ind"], graph["n_variable_ind"]
    dyn = casadi.SX.sym("p", nd)
    z = casadi.SX.sym("z", nv)
    nodes = [None]  # 1-based
    nodes += [dyn[i] for i in range(nd)]
    nodes += [z[i] for i in range(nv)]
    nodes += [casadi.SX(c) for c in graph["constant_vec"][1]]
    names = {op["op_code"]: op["name"] for op in graph["op_define_vec"][1]}
    unary = {
        "neg": lambda a: -a,
        "sin": casadi.sin,
        "cos": casadi.cos,
        "tan": casadi.tan,
        "sqrt": casadi.sqrt,
        "exp": casadi.exp,
        "log": casadi.log,
        "tanh": casadi.tanh,
        "sinh": casadi.sinh,
        "cosh": casadi.cosh,
        "asin": casadi.asin,
        "acos": casadi.acos,
        "atan": casadi.atan,
        "abs": casadi.fabs,
        "sign": casadi.sign,
        "expm1": casadi.expm1,
        "log1p": casadi.log1p,
        "erf": casadi.erf,
    }
    binary = {
        "add": lambda a, b: a + b,
        "sub": lambda a, b: a - b,
        "mul": lambda a, b: a * b,
        "div": lambda a, b: a / b,
        "pow": lambda a, b: a**b,
        "azmul": lambda a, b: a * b,  # absolute-zero multiply: equal for finite values
    }
    for usage in graph["op_usage_vec"][1]:
        op = names[usage[0]]
        if op == "sum":
            nodes.append(casadi.sum1(casadi.vertcat(*[nodes[a] for a in usage[3]])))
        elif op in unary:
            nodes.append(unary[op](nodes[usage[1]]))
        elif op in binary:
            nodes.append(binary[op](nodes[usage[1]], nodes[usage[2]]))
        elif op.startswith("comp_"):
            continue  # comparisons recorded for CppAD's checks: no result node
        elif op.startswith("cexp_"):
            left, right, if_true, if_false = (nodes[a] for a in usage[1:5])
            test = {"cexp_eq": left == right, "cexp_le": left <= right, "cexp_lt": left < right}[op]
            nodes.append(casadi.if_else(test, if_true, if_false))
        else:
            raise NotImplementedError(f"CppAD graph operator '{op}' in {name}")
    y = casadi.vertcat(*[nodes[i] for i in graph["dependent_vec"][1]])
    return casadi.Function(name, [z, dyn], [y])


def build_nlp(casadi, st: dict):
    """The exported NLP as CasADi expressions of the *scaled* variables (Ipopt's user scaling, x = x~ / s)."""
    n, m = st["variables"], st["constraints"]
    xs = casadi.SX.sym("x", n)
    sx = np.asarray(st["x_scaling"]) if st["x_scaling"] else np.ones(n)
    sg = np.asarray(st["g_scaling"]) if st["g_scaling"] else np.ones(m)
    x = xs / casadi.DM(sx)

    def linear(t: dict, vector, rows: int):
        if not t["rows"]:
            return casadi.SX.zeros(rows, 1)
        a = casadi.DM.triplet(t["rows"], t["cols"], casadi.DM(t["values"]), rows, vector.shape[0])
        return casadi.mtimes(casadi.sparsify(a), vector)

    g = linear(st["linear_x"], x, m)
    f = casadi.SX(0)
    for k, ph in enumerate(st["phases"]):
        fun = graph_function(casadi, ph["graph"], f"phase{k}")
        nodes, nz, nd = ph["nodes"], ph["inputs"], ph["dynamics"]
        zi = np.asarray(ph["z_index"]).reshape(nodes, nz)
        dyn = np.asarray(ph["dynamic"]).reshape(nodes, nd) if nd else np.zeros((nodes, 0))
        mapped = fun.map(nodes, "serial")
        zmat = casadi.horzcat(*[x[zi[j].tolist()] for j in range(nodes)])
        y = casadi.reshape(mapped(zmat, casadi.DM(dyn.T)), -1, 1)  # column j = node j, stacked node-major
        g += linear(ph["linear_y"], y, m)
        f += casadi.dot(casadi.DM(ph["objective_y"]), y)
    if st["endpoint"]:
        efun = graph_function(casadi, st["endpoint"], "endpoint")
        ye = efun(x[st["endpoint_index"]], casadi.DM.zeros(st["endpoint"]["n_dynamic_ind"], 1))
        g += linear(st["linear_endpoint"], ye, m)
        f += casadi.dot(casadi.DM(st["objective_endpoint"]), ye)
    scaled = {"x": xs, "f": f * st["objective_scaling"], "g": g * casadi.DM(sg)}
    return scaled, sx, sg, casadi.Function("check", [xs], [f, g])


def bounds(values: list, missing: float) -> np.ndarray:
    """JSON has no infinity: the exporter's unbounded sides arrive as null."""
    return np.array([missing if v is None else v for v in values], dtype=float)


def solve_casadi(casadi, st: dict) -> dict:
    start = time.perf_counter()
    nlp, sx, sg, check = build_nlp(casadi, st)
    x0 = np.asarray(st["x0"])
    f0, g0 = check(x0 * sx)
    f_error = abs(float(f0) - st["objective_at_x0"])
    g_error = float(np.max(np.abs(np.asarray(g0).ravel() - np.asarray(st["constraints_at_x0"]))))
    options = {k: v for k, v in st["ipopt_options"].items() if k not in ("print_level",)}
    options["print_level"] = 0
    options["sb"] = "yes"
    options["nlp_scaling_method"] = "none"  # the user scaling is already the change of variables above
    solver = casadi.nlpsol("gait", "ipopt", nlp, {"ipopt": options, "print_time": False})
    setup = time.perf_counter() - start
    start = time.perf_counter()
    r = solver(
        x0=x0 * sx,
        lbx=bounds(st["x_lower"], -np.inf) * sx,
        ubx=bounds(st["x_upper"], np.inf) * sx,
        lbg=bounds(st["g_lower"], -np.inf) * sg,
        ubg=bounds(st["g_upper"], np.inf) * sg,
    )
    wall = time.perf_counter() - start
    stats = solver.stats()
    eval_time = sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_"))
    return {
        "status": stats["return_status"],
        "iterations": stats["iter_count"],
        "solve_s": wall,
        "nlp_s": eval_time,
        "objective": float(r["f"]) / st["objective_scaling"],
        "setup_s": setup,
        "f_error": f_error,
        "g_error": g_error,
    }


def solve_crutchgait(config: Path, out: Path) -> dict:
    subprocess.run(
        [program("crutchgait-solve"), str(config), "-o", str(out), "--overwrite"],
        check=False,
        stdout=subprocess.DEVNULL,
    )
    r = json.loads((out / "result.json").read_text())
    return {
        "status": r["status"],
        "iterations": r["iterations"],
        "solve_s": r["solve_time_s"],
        "nlp_s": r["nlp_evaluation_time_s"],
        "objective": r["objective"],
    }


def casadi_ipopt_version(casadi) -> str:
    """The Ipopt bundled with CasADi, from its library's file name (libipopt.so.3.14.19)."""
    names = sorted(p.name for p in Path(casadi.__file__).parent.glob("libipopt.so.*.*.*"))
    return names[-1].removeprefix("libipopt.so.") if names else "unknown"


def main() -> int:
    try:
        import casadi
    except ImportError:
        print("bench_casadi_gait: CasADi is not installed (pip install -r scripts/requirements-bench.txt)")
        return 0
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # CasADi's MUMPS: one core, like ours
    config = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "examples" / "swing_through_2d.toml"
    work = Path(tempfile.mkdtemp(prefix="bench_casadi_gait_"))
    try:
        exported = work / "nlp.json"
        subprocess.run([program("crutchgait-nlp-export"), str(config), str(exported)], check=True)
        st = json.loads(exported.read_text())
        print(f"{config.name}: {st['variables']} variables, {st['constraints']} constraints")
        ours = solve_crutchgait(config, work / "result")
        theirs = solve_casadi(casadi, st)
        print(
            f"CasADi rebuild at the start point: |objective difference| {theirs['f_error']:.2e}, "
            f"max |constraint difference| {theirs['g_error']:.2e} (CasADi graph construction and "
            f"solver setup {theirs['setup_s']:.1f} s, not counted below)"
        )
        print(f"{'':12s} {'status':>28s} {'iter':>5s} {'solve s':>8s} {'NLP eval s':>10s} {'objective':>10s}")
        for name, r in (("crutchgait", ours), ("CasADi", theirs)):
            print(
                f"{name:12s} {r['status']:>28s} {r['iterations']:5d} {r['solve_s']:8.2f} {r['nlp_s']:10.2f}"
                f" {r['objective']:10.6f}"
            )
        per_iteration = (ours["solve_s"] / ours["iterations"]) / (theirs["solve_s"] / theirs["iterations"])
        print(
            f"time ratio crutchgait / CasADi: {ours['solve_s'] / theirs['solve_s']:.2f} (solve), "
            f"{ours['nlp_s'] / max(theirs['nlp_s'], 1e-9):.2f} (NLP evaluations), "
            f"{per_iteration:.2f} (solve time per iteration); CasADi {casadi.__version__} with Ipopt "
            f"{casadi_ipopt_version(casadi)}, crutchgait with Debian's Ipopt 3.11.9"
        )
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
