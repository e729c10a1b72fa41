"""Reading the CSV files of the data folder: trajectories, scaling, profiles,
checked column by column with errors naming the file, line and column."""

import csv
import math
import os

import numpy as np

from plotting.common import InputError


def read_csv(path, required):
    """Return (header, rows) of a CSV file that has the `required` columns."""
    if not os.path.isfile(path):
        raise InputError(path, "expected a CSV file, found none")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            lines = [row for row in csv.reader(f) if any(c.strip() for c in row)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(path, f"expected a readable UTF-8 CSV file ({e})")
    if not lines:
        raise InputError(path, "expected a header row, the file is empty")
    header = [c.strip() for c in lines[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(path, "expected column(s) " + ", ".join(missing)
                         + " in the header row")
    rows = lines[1:]
    for k, row in enumerate(rows):
        if len(row) != len(header):
            raise InputError(path, f"line {k + 2}: expected {len(header)} "
                             f"fields as in the header, found {len(row)}")
    return header, rows


def to_float(path, line, column, text, allow_empty=False):
    """Parse one field as a float (None for an empty/nan field if allowed)."""
    text = text.strip()
    if allow_empty and text.lower() in ("", "nan"):
        return None
    try:
        return float(text)
    except ValueError:
        raise InputError(path, f"line {line}, column '{column}': expected a "
                         f"number, found '{text}'")


def read_trajectory(path):
    """Read a trajectory CSV into arrays t (k), p (k, m, 2), h (k, n, 2), r (k, m, 2)."""
    if not os.path.isfile(path):
        raise InputError(path, "expected a trajectory CSV file, found none")
    header, _ = read_csv(path, ["t", "p1_x", "p1_y", "h1_x", "h1_y"])
    m = 0
    while f"p{m + 1}_x" in header:
        m += 1
    n = 0
    while f"h{n + 1}_x" in header:
        n += 1
    p_cols = [f"p{j}_{a}" for j in range(1, m + 1) for a in "xy"]
    h_cols = [f"h{i}_{a}" for i in range(1, n + 1) for a in "xy"]
    r_cols = [f"r{j}_{a}" for j in range(1, m + 1) for a in "xy"]
    columns = ["t"] + p_cols + h_cols + r_cols
    header, rows = read_csv(path, columns)
    if len(rows) < 2:
        raise InputError(path, f"expected at least 2 data rows, found {len(rows)}")
    index = [header.index(c) for c in columns]
    data = np.empty((len(rows), len(columns)))
    for k, row in enumerate(rows):
        for c, (name, i) in enumerate(zip(columns, index)):
            value = to_float(path, k + 2, name, row[i])
            if not math.isfinite(value):
                raise InputError(path, f"line {k + 2}, column '{name}': "
                                 f"expected a finite number, found '{row[i].strip()}'")
            data[k, c] = value
    t = data[:, 0]
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0))
        raise InputError(path, f"line {k + 3}: expected t to increase strictly")
    p = data[:, 1:1 + 2 * m].reshape(-1, m, 2)
    h = data[:, 1 + 2 * m:1 + 2 * m + 2 * n].reshape(-1, n, 2)
    r = data[:, 1 + 2 * m + 2 * n:].reshape(-1, m, 2)
    return dict(path=path, t=t, p=p, h=h, r=r, m=m, n=n)


def read_scaling(path):
    """Read scaling.csv into a list of dicts (solver, m, n, tau, success)."""
    columns = ["solver", "m", "n", "tau_median_s", "success_rate"]
    header, rows = read_csv(path, columns)
    if not rows:
        raise InputError(path, "expected at least one data row, found none")
    col = {c: header.index(c) for c in columns}
    points = []
    for k, row in enumerate(rows):
        line = k + 2
        solver = row[col["solver"]].strip()
        if not solver:
            raise InputError(path, f"line {line}, column 'solver': expected a name")
        m = to_float(path, line, "m", row[col["m"]])
        n = to_float(path, line, "n", row[col["n"]])
        if not (m >= 1 and m == int(m) and n == int(n)):
            raise InputError(path, f"line {line}: expected whole m >= 1 and n")
        if n != m and n != 2 * m:
            raise InputError(path, f"line {line}: expected n = m or n = 2m, "
                             f"found m = {int(m)}, n = {int(n)}")
        tau = to_float(path, line, "tau_median_s", row[col["tau_median_s"]],
                       allow_empty=True)
        if tau is not None and not (math.isfinite(tau) and tau > 0):
            raise InputError(path, f"line {line}, column 'tau_median_s': "
                             "expected seconds > 0, empty or nan")
        success = to_float(path, line, "success_rate", row[col["success_rate"]])
        if not 0 <= success <= 1:
            raise InputError(path, f"line {line}, column 'success_rate': "
                             "expected a number in [0, 1]")
        # The spread over the repetitions, when the file carries it.
        spread = {}
        for key, name in (("low", "tau_low_s"), ("high", "tau_high_s")):
            value = None
            if name in header:
                value = to_float(path, line, name, row[header.index(name)],
                                 allow_empty=True)
            if value is not None and not (math.isfinite(value) and value > 0):
                raise InputError(path, f"line {line}, column '{name}': "
                                 "expected seconds > 0, empty or nan")
            spread[key] = value
        if tau is None or None in spread.values() or \
                not spread["low"] <= tau <= spread["high"]:
            spread = dict(low=None, high=None)
        spread["repetitions"] = None
        if "repetitions" in header:
            count = to_float(path, line, "repetitions",
                             row[header.index("repetitions")], allow_empty=True)
            if count is not None and not (count >= 1 and count == int(count)):
                raise InputError(path, f"line {line}, column 'repetitions': "
                                 "expected a whole number >= 1")
            spread["repetitions"] = None if count is None else int(count)
        points.append(dict(solver=solver, m=int(m), n=int(n), tau=tau,
                           success=success, **spread))
    return points


def read_profile(path):
    """Read profile.csv into {solver: (factors, fractions)} in file order."""
    columns = ["solver", "factor", "fraction"]
    header, rows = read_csv(path, columns)
    if not rows:
        raise InputError(path, "expected at least one data row, found none")
    col = {c: header.index(c) for c in columns}
    curves = {}
    for k, row in enumerate(rows):
        line = k + 2
        solver = row[col["solver"]].strip()
        if not solver:
            raise InputError(path, f"line {line}, column 'solver': expected a name")
        factor = to_float(path, line, "factor", row[col["factor"]])
        fraction = to_float(path, line, "fraction", row[col["fraction"]])
        if math.isnan(factor) or factor < 1:
            raise InputError(path, f"line {line}, column 'factor': "
                             "expected a ratio >= 1 or inf")
        if not 0 <= fraction <= 1:
            raise InputError(path, f"line {line}, column 'fraction': "
                             "expected a number in [0, 1]")
        factors, fractions = curves.setdefault(solver, ([], []))
        if factors and (factor < factors[-1] or math.isinf(factors[-1])):
            raise InputError(path, f"line {line}: expected the factors of "
                             f"'{solver}' ascending, with inf only last")
        factors.append(factor)
        fractions.append(fraction)
    return curves


def read_montecarlo_sweep(path):
    """Read montecarlo-sweep.csv into {scenario: {method: [(radius, rate,
    low, high)]}} in file order."""
    columns = ["scenario", "method", "radius", "rate", "ci_low", "ci_high"]
    header, rows = read_csv(path, columns)
    col = {c: header.index(c) for c in columns}
    out = {}
    for k, row in enumerate(rows):
        line = k + 2
        values = [to_float(path, line, c, row[col[c]])
                  for c in ("radius", "rate", "ci_low", "ci_high")]
        if not (values[0] >= 0 and all(0 <= v <= 1 for v in values[1:])):
            raise InputError(path, f"line {line}: expected a radius >= 0 and "
                             "rates in [0, 1]")
        scenario = row[col["scenario"]].strip()
        method = row[col["method"]].strip()
        out.setdefault(scenario, {}).setdefault(method, []).append(tuple(values))
    return out


def read_root_tracking(path):
    """Read root-tracking.csv into {scenario: [(method, rate, low, high)]} in
    file order."""
    columns = ["scenario", "method", "rate", "ci_low", "ci_high"]
    header, rows = read_csv(path, columns)
    col = {c: header.index(c) for c in columns}
    out = {}
    for k, row in enumerate(rows):
        line = k + 2
        values = [to_float(path, line, c, row[col[c]])
                  for c in ("rate", "ci_low", "ci_high")]
        if not all(0 <= v <= 1 for v in values):
            raise InputError(path, f"line {line}: expected rates in [0, 1]")
        out.setdefault(row[col["scenario"]].strip(), []).append(
            (row[col["method"]].strip(), *values))
    return out


class DataDir:
    """Reads each input file once and remembers the result or the error."""

    def __init__(self, root):
        self.root = root
        self.cache = {}

    def _get(self, name, reader):
        if name not in self.cache:
            path = os.path.join(self.root, name)
            try:
                self.cache[name] = reader(path)
            except InputError as e:
                self.cache[name] = e
        value = self.cache[name]
        if isinstance(value, InputError):
            raise value
        return value

    def trajectory(self, scenario, design):
        return self._get(f"trajectory-{scenario}-{design}.csv", read_trajectory)

    def header_only(self, name):
        """True when `name` is missing or has its header line only: the run
        (a filtered one) had no benchmarks of that family. Such a figure is
        left out; a file with malformed rows is still an error."""
        path = os.path.join(self.root, name)
        if not os.path.exists(path):
            return True
        with open(path, encoding="utf-8") as f:
            return sum(1 for line in f if line.strip()) <= 1

    def scaling(self):
        """The scaling points, or None when the run had no scaling/ entries."""
        if self.header_only("scaling.csv"):
            return None
        return self._get("scaling.csv", read_scaling)

    def profile(self):
        """The Table II profile, or None when the run had no Table II entries."""
        if self.header_only("profile.csv"):
            return None
        return self._get("profile.csv", read_profile)

    def montecarlo_sweep(self):
        """The success rate per radius, or None without sweep rows."""
        if self.header_only("montecarlo-sweep.csv"):
            return None
        return self._get("montecarlo-sweep.csv", read_montecarlo_sweep)

    def root_tracking(self):
        """The tracking grid's success rates, or None without tracking rows."""
        if self.header_only("root-tracking.csv"):
            return None
        return self._get("root-tracking.csv", read_root_tracking)

    def testset_profile(self):
        """The test-set profile, or None when the run had no testset/ entries."""
        if self.header_only("testset-profile.csv"):
            return None
        return self._get("testset-profile.csv", read_profile)


# --------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------
