"""herdbench from Python: implicit control of herds and its root solvers.

The same runs as the ``herdbench`` command, through its C++ libraries
(``herdbench._core``): ``simulate`` writes exactly what ``herdbench simulate``
writes, ``montecarlo`` returns montecarlo.json's content, ``solve`` is one
solve of a root solver. Bad input raises ``ValueError`` with the command
line's message (file, field, what was expected). docs/python.md.
"""

import csv
import io
import json
import os
import tempfile
from dataclasses import dataclass

import numpy as np

from . import _core
from ._core import Problem

__all__ = [
    "Problem", "Run", "SolveReport", "montecarlo", "simulate", "solve",
    "solvers", "testset", "__version__",
]

__version__ = _core.version()
__commit__ = _core.commit()

# The options every backend shares; any other key of solve's `options` is
# one of the backend's own (docs/solvers.md).
_COMMON_OPTIONS = ("residual_tolerance", "step_tolerance", "max_iterations",
                   "time_limit_s", "profile")


def _column(values):
    """One trajectory.csv column as a numpy array: whole numbers as int64,
    other numbers (nan included) as float64, anything else as str."""
    try:
        return np.array([int(v) for v in values], dtype=np.int64)
    except ValueError:
        pass
    try:
        return np.array([float(v) for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


def _read_trajectory(text):
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    columns = list(zip(*body)) if body else [()] * len(header)
    return {name: _column(list(values)) for name, values in zip(header, columns)}


class Run:
    """One closed-loop run: ``summary`` (summary.json as a dict),
    ``trajectory`` (trajectory.csv as a dict of numpy arrays keyed by its
    column names), ``line`` (the command line's one-line summary)."""

    _FILES = ("trajectory.csv", "summary.json")

    def __init__(self, files, line):
        self._files = files
        self.line = line
        self.summary = json.loads(files["summary.json"].decode("utf-8"))
        self.trajectory = _read_trajectory(files["trajectory.csv"].decode("utf-8"))

    def save(self, folder):
        """Writes trajectory.csv and summary.json into `folder` (created if
        needed), byte for byte what ``herdbench simulate --out folder``
        writes; each file is written under a temporary name and renamed, so
        no half-written file is ever left."""
        os.makedirs(folder, exist_ok=True)
        for name in self._FILES:
            target = os.path.join(folder, name)
            handle, staged = tempfile.mkstemp(prefix=f".{name}.", dir=folder)
            try:
                with os.fdopen(handle, "wb") as out:
                    out.write(self._files[name])
                    out.flush()
                    os.fsync(out.fileno())
                os.replace(staged, target)
            except BaseException:
                if os.path.exists(staged):
                    os.unlink(staged)
                raise

    def __repr__(self):
        return f"<herdbench.Run {self.line}>"


def simulate(scenario, *, controller=None, solver=None, integrator=None,
             jacobian=None, overrides=None):
    """Runs `scenario` (a name such as "paper/table1-inverse" or a path) in
    closed loop, as ``herdbench simulate`` with --controller, --solver,
    --integrator, --jacobian and one --set per entry of `overrides` (dotted
    paths, applied in order after the shorthands). Returns a Run."""
    with tempfile.TemporaryDirectory(prefix="herdbench-run-") as work:
        folder = os.path.join(work, "run")
        line = _core.simulate_into(os.fspath(scenario), controller, solver,
                                   integrator, jacobian, overrides, folder)
        files = {}
        for name in Run._FILES:
            with open(os.path.join(folder, name), "rb") as f:
                files[name] = f.read()
    return Run(files, line)


def montecarlo(scenario, runs, seed, *, perturb=0.3, jobs=None,
               run_cpu_limit_s=0, controller=None, solver=None,
               integrator=None, jacobian=None, overrides=None):
    """``herdbench montecarlo``: `runs` runs from positions perturbed within
    `perturb` metres, run i seeded from (seed, i), in `jobs` worker
    processes (default: the number of CPUs; the result does not depend on
    it). Returns montecarlo.json's content as a dict."""
    if jobs is None:
        jobs = _core.default_jobs()
    text = _core.montecarlo_json(os.fspath(scenario), controller, solver,
                                 integrator, jacobian, overrides, int(runs),
                                 int(seed), float(perturb), int(jobs),
                                 int(run_cpu_limit_s))
    return json.loads(text)


def solvers():
    """Every registered root solver: name, available, library,
    library_version, capabilities (a dict of booleans) and options, as
    ``herdbench list --json`` lists them."""
    return json.loads(_core.listing_json())["solvers"]


@dataclass
class SolveReport:
    """One solve: ``status`` (converged, max_iterations, stalled, ...),
    ``stopped_by``, ``iterations``, ``residual`` (the recomputed norm of
    h(u), m/s), ``u`` (the returned point), and the counts and timing."""
    status: str
    stopped_by: str
    iterations: int
    residual: float
    u: np.ndarray
    step_norm: float
    solve_time_s: float
    residual_evaluations: int
    jacobian_evaluations: int
    native_code: int
    native_message: str

    @property
    def converged(self):
        return self.status == "converged"


def solve(problem, u0, solver, options=None):
    """One solve of `problem` from `u0` with the root solver `solver` (see
    solvers()). `options`: the common ones (residual_tolerance,
    step_tolerance, max_iterations, time_limit_s, profile) and the
    backend's own (docs/solvers.md); the ones not given keep their
    defaults. Returns a SolveReport."""
    if options is not None and not isinstance(options, dict):
        raise ValueError("options: expected a dict of option names to values, "
                         f"got {type(options).__name__}")
    backend = dict(options or {})
    common = {name: backend.pop(name, None) for name in _COMMON_OPTIONS}
    u = np.asarray(u0, dtype=np.float64)
    report = _core.solve(problem, u, solver, common["residual_tolerance"],
                         common["step_tolerance"], common["max_iterations"],
                         common["time_limit_s"], common["profile"], backend)
    return SolveReport(**report)


def testset(name="herd-v1", seed=1):
    """The problems of a test set (docs/testset.md), generated: one dict
    each with its labels (id, model, origin, distance_class, ...), x,
    x_star, u0, u_star and a Problem under "problem"."""
    return _core.testset_problems(name, int(seed))
