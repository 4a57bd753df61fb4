"""Benchmark of the optimal-control engine (not a test).

Solves the analytic test problems at several mesh sizes and prints iterations, total time, time in NLP
evaluations and time in Ipopt. For one mid-size problem (brachistochrone, 50 intervals of degree 3) it also
builds the same LGR transcription in CasADi (same variables, constraints, start point, bounds and Ipopt
options) and prints the time ratio. CasADi comes from scripts/requirements-bench.txt; without it that part
is skipped. Needs a build with the tests (the problems are test fixtures). Run: python benchmarks/bench_ocp.py
"""

import sys
import time
from pathlib import Path

import crutchgait  # noqa: F401  (locates the installed package and its C++ module)
import numpy as np
from crutchgait._core import ocp

# The analytic problems are test fixtures: the module crutchgait_test_support of the build tree.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "support"))
import find_test_support  # noqa: E402

find_test_support.add_to_path()
import crutchgait_test_support as fixtures  # noqa: E402

PROBLEMS = ["lqr", "bryson_denham", "brachistochrone"]
MESHES = [(10, 3), (25, 3), (50, 3), (100, 3), (200, 3)]
IPOPT = {"tol": 1e-8, "linear_solver": "mumps"}


def bench_engine():
    print("crutchgait OCP engine (exact Hessian, MUMPS, default scaling from bounds)")
    header = f"{'problem':16s} {'mesh':>8s} {'vars':>6s} {'iter':>5s} {'total s':>9s} {'NLP eval s':>11s}"
    print(header + f" {'Ipopt s':>9s} {'build s':>8s} {'status':>10s} {'obj. error':>10s}")
    for name in PROBLEMS:
        for intervals, degree in MESHES:
            start = time.perf_counter()
            r = fixtures.solve_test_problem(name, intervals=intervals, degree=degree, ipopt_options=IPOPT)
            wall = time.perf_counter() - start
            t = r.timing
            build = wall - t["total"]
            print(
                f"{name:16s} {intervals:4d}x{degree:<3d} {r.variables:6d} {r.iterations:5d} {t['total']:9.4f}"
                f" {t['nlp_evaluation']:11.4f} {t['solver']:9.4f} {build:8.4f} {r.status:>10s}"
                f" {r.analytic['objective_error']:10.2e}"
            )


def casadi_brachistochrone(casadi, intervals, degree, options):
    """The transcription of bench problem 'brachistochrone' rebuilt in CasADi, entry for entry."""
    nlp = fixtures.transcribe_test_problem("brachistochrone", intervals, degree, scaling="none")
    lgr = ocp.lgr(degree)
    nx, nu, g = 3, 1, 9.81
    n = len(nlp["x0"])
    w = casadi.SX.sym("w", n)
    t0, tf = w[0], w[1]

    def state(j):
        return w[2 + j * (nx + nu) : 2 + j * (nx + nu) + nx]

    def control(j):
        return w[2 + j * (nx + nu) + nx]

    h = 0.5 / intervals
    defects = []
    for k in range(intervals):
        b = k * degree
        for i in range(degree):
            x, u = state(b + i), control(b + i)
            f = casadi.vertcat(x[2] * casadi.sin(u), x[2] * casadi.cos(u), g * casadi.cos(u))
            dx = sum(lgr["differentiation"][i, c] * state(b + c) for c in range(degree + 1))
            defects.append(dx - h * (tf - t0) * f)
    problem = {"x": w, "f": tf, "g": casadi.vertcat(*defects)}
    start = time.perf_counter()
    solver = casadi.nlpsol("solver", "ipopt", problem, {"ipopt": options, "print_time": False})
    build = time.perf_counter() - start
    start = time.perf_counter()
    sol = solver(x0=nlp["x0"], lbx=nlp["x_lower"], ubx=nlp["x_upper"], lbg=nlp["g_lower"], ubg=nlp["g_upper"])
    wall = time.perf_counter() - start
    stats = solver.stats()
    evaluation = sum(
        stats.get(f"t_wall_{key}", 0.0)
        for key in ("nlp_f", "nlp_g", "nlp_grad", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")
    )
    return float(sol["f"]), stats["iter_count"], wall, build, stats["return_status"], evaluation


def bench_casadi(intervals=50, degree=3):
    try:
        import casadi
    except ImportError:
        print(
            "\nCasADi comparison skipped: casadi is not installed"
            " (pip install -r scripts/requirements-bench.txt)"
        )
        return
    options = {"tol": 1e-8, "linear_solver": "mumps", "print_level": 0, "sb": "yes"}
    print(
        f"\nSame transcription in CasADi {casadi.__version__}"
        f" (brachistochrone {intervals}x{degree}, no user scaling)"
    )
    ours = []
    theirs = []
    for _ in range(3):  # best of three: the machine is shared
        start = time.perf_counter()
        r = fixtures.solve_test_problem(
            "brachistochrone", intervals=intervals, degree=degree, scaling="none", ipopt_options=options
        )
        ours.append((time.perf_counter() - start, r))
        theirs.append(casadi_brachistochrone(casadi, intervals, degree, options))
    wall, r = min(ours, key=lambda item: item[0])
    objective, iterations, c_wall, c_build, c_status, c_eval = min(theirs, key=lambda item: item[2])
    print(f"  crutchgait: {r.iterations} iterations, objective {r.objective:.10f}, build+solve {wall:.4f} s")
    print(
        f"              (solve {r.timing['total']:.4f} s,"
        f" of which NLP evaluation {r.timing['nlp_evaluation']:.4f} s)"
    )
    print(
        f"  CasADi:     {iterations} iterations, objective {objective:.10f},"
        f" solve {c_wall:.4f} s ({c_status})"
    )
    print(f"              (NLP evaluation {c_eval:.4f} s; + {c_build:.4f} s to build the solver)")
    print(f"  objective difference {abs(objective - r.objective):.2e}")
    print(f"  time ratio CasADi / crutchgait (solve): {c_wall / r.timing['total']:.2f}")
    print(f"  time ratio CasADi / crutchgait (build + solve): {(c_wall + c_build) / wall:.2f}")
    print(f"  time ratio CasADi / crutchgait (NLP evaluation): {c_eval / r.timing['nlp_evaluation']:.2f}")
    print(
        "  note: CasADi's wheel bundles its own Ipopt 3.14 and MUMPS; ours is Debian's Ipopt 3.11.9 + MUMPS."
    )


if __name__ == "__main__":
    np.set_printoptions(precision=4)
    bench_engine()
    bench_casadi()
