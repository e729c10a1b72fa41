#!/usr/bin/python3
"""Writes tests/data/robotarium/barrier_fixture.csv: barrier-certificate QPs
solved with cvxopt, the solver of the Robotarium Python simulator.

Each case is a seeded random configuration of N robots with nominal
commands; the QP is set up the way the Robotarium Python simulator (v1)
sets up its certificates (docs/robotarium.md):

  si:  every nominal velocity scaled to norm <= magnitude_limit, then
       min ||v - v_hat||^2 s.t. -2 (x_i - x_j)^T (v_i - v_j) <= gamma h_ij^3,
       h_ij = ||x_i - x_j||^2 - D^2, for every pair i < j (pair order
       (0,1), (0,2), ..., (1,2), ...), as cvxopt.solvers.qp(H = 2I,
       q = -2 v_hat, G = A, h = b).
  uni: poses (x, y, theta) and commands (v, omega); projected points
       p = x + d [cos, sin], xi = R(theta) diag(1, d) [v, omega], each xi
       scaled to norm <= magnitude_limit, the same QP on the p with
       D = D_s + margins * d, and back [v, omega] = diag(1, 1/d) R^T xi.

The simulator runs cvxopt with loose tolerances (reltol = feastol = 1e-2);
this script keeps its matrices but solves to tight tolerances, so the
fixture holds the exact QP solutions the C++ backends must reproduce.

Inputs are written rounded to 1e-6 (so their decimal strings are exact
inputs for both sides), solutions with 17 significant digits.

Usage: tools/robotarium/make_barrier_fixture.py [--cases 1200] [--seed 20261214]
       [--output tests/data/robotarium/barrier_fixture.csv]
"""

import argparse
import math
import os
import sys

import numpy as np
from cvxopt import matrix, solvers

ARENA_X = 1.5
ARENA_Y = 0.9


def pairwise_qp(points, v_hat, safety_distance, gain):
    n = points.shape[0]
    rows = []
    rhs = []
    for i in range(n - 1):
        for j in range(i + 1, n):
            e = points[i] - points[j]
            h = float(e @ e) - safety_distance ** 2
            row = np.zeros(2 * n)
            row[2 * i:2 * i + 2] = -2.0 * e
            row[2 * j:2 * j + 2] = 2.0 * e
            rows.append(row)
            rhs.append(gain * h ** 3)
    return np.array(rows), np.array(rhs)


def solve_cvxopt(v_hat, a, b):
    n = v_hat.size
    p = matrix(2.0 * np.eye(n))
    q = matrix(-2.0 * v_hat)
    sol = solvers.qp(p, q, matrix(a), matrix(b))
    x = np.array(sol['x']).reshape(-1)
    z = np.array(sol['z']).reshape(-1)
    # Accept only a solution that satisfies the KKT conditions tightly.
    stationarity = np.max(np.abs(2.0 * x - 2.0 * v_hat + a.T @ z))
    violation = np.max(a @ x - b)
    scale = 1.0 + np.max(np.abs(v_hat))
    if sol['status'] != 'optimal' or stationarity > 1e-9 * scale or violation > 1e-10:
        return None, None
    return x, z


def scale_rows(v, limit):
    v = v.copy()
    for i in range(v.shape[0]):
        norm = np.linalg.norm(v[i])
        if norm > limit:
            v[i] *= limit / norm
    return v


def random_positions(rng, n, safety_distance):
    """Positions of one of three kinds: spread out, clustered, or with a
    pair placed close to (sometimes just inside) the safety distance."""
    kind = rng.choice(['spread', 'cluster', 'near'], p=[0.25, 0.45, 0.30])
    for _ in range(1000):
        if kind == 'spread':
            pts = np.column_stack([rng.uniform(-ARENA_X, ARENA_X, n),
                                   rng.uniform(-ARENA_Y, ARENA_Y, n)])
        else:
            radius = rng.uniform(0.15, 0.5) * math.sqrt(n)
            centre = np.array([rng.uniform(-1.0, 1.0), rng.uniform(-0.5, 0.5)])
            pts = centre + rng.uniform(-radius, radius, size=(n, 2)) * [1.0, 0.7]
        if kind == 'near':
            i, j = rng.choice(n, size=2, replace=False)
            angle = rng.uniform(-math.pi, math.pi)
            dist = safety_distance * rng.uniform(0.9, 1.1)
            pts[j] = pts[i] + dist * np.array([math.cos(angle), math.sin(angle)])
        pts = np.round(pts, 6)
        d = [np.linalg.norm(pts[i] - pts[j]) for i in range(n) for j in range(i + 1, n)]
        if min(d) > 0.03:
            return pts, kind
    raise RuntimeError('could not place robots')


def nominal_velocities(rng, pts):
    """Random velocities, most aimed at other robots so that constraints
    bind; some above the magnitude limit."""
    n = pts.shape[0]
    centre = pts.mean(axis=0)
    v = np.zeros((n, 2))
    for i in range(n):
        speed = rng.uniform(0.0, 0.3)
        if rng.uniform() < 0.7:
            target = pts[rng.integers(n)] if rng.uniform() < 0.5 else centre
            direction = target - pts[i]
            if np.linalg.norm(direction) < 1e-9:
                direction = rng.normal(size=2)
        else:
            direction = rng.normal(size=2)
        v[i] = speed * direction / np.linalg.norm(direction)
    return np.round(v, 6)


SI_PARAMETERS = [(0.14, 30.0, 0.2), (0.17, 100.0, 0.2)]
# (D_s, gamma, d, magnitude limit, margins): the authors' values with the
# MATLAB D = D_s + 2d, and the Python simulator's with D = D_s + d.
UNI_PARAMETERS = [(0.14, 30.0, 0.05, 0.2, 2.0), (0.12, 100.0, 0.05, 0.2, 1.0)]


def fmt_in(values):
    return ','.join('%.6f' % v for v in values)


def fmt_out(values):
    return ','.join('%.17g' % v for v in values)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--cases', type=int, default=1200)
    parser.add_argument('--seed', type=int, default=20261214)
    parser.add_argument('--output', default=os.path.join(
        os.path.dirname(__file__), '..', '..', 'tests', 'data', 'robotarium',
        'barrier_fixture.csv'))
    args = parser.parse_args()
    solvers.options['show_progress'] = False
    solvers.options['abstol'] = 1e-14
    solvers.options['reltol'] = 1e-14
    solvers.options['feastol'] = 1e-14
    solvers.options['maxiters'] = 200
    solvers.options['refinement'] = 3

    rng = np.random.default_rng(args.seed)
    lines = []
    active_cases = 0
    near_cases = 0
    rejected = 0
    while len(lines) < args.cases:
        uni = len(lines) % 3 == 2  # one third unicycle cases
        n = int(rng.integers(2, 11))
        if not uni:
            ds, gain, limit = SI_PARAMETERS[int(rng.integers(len(SI_PARAMETERS)))]
            pts, kind = random_positions(rng, n, ds)
            v_nominal = nominal_velocities(rng, pts)
            v_hat = scale_rows(v_nominal, limit).reshape(-1)
            a, b = pairwise_qp(pts, v_hat, ds, gain)
            x, z = solve_cvxopt(v_hat, a, b)
            if x is None:
                rejected += 1
                continue
            params = [ds, gain, limit, 0.0, 0.0]
            state = pts
            solution = x
        else:
            ds, gain, d, limit, margins = UNI_PARAMETERS[int(rng.integers(len(UNI_PARAMETERS)))]
            pts, kind = random_positions(rng, n, ds + margins * d)
            theta = np.round(rng.uniform(-math.pi, math.pi, n), 6)
            commands = np.column_stack([rng.uniform(-0.2, 0.2, n), rng.uniform(-3.6, 3.6, n)])
            # Half of the robots drive towards the others' centre.
            centre = pts.mean(axis=0)
            for i in range(n):
                if rng.uniform() < 0.5:
                    theta[i] = round(math.atan2(centre[1] - pts[i][1], centre[0] - pts[i][0]), 6)
                    commands[i] = [rng.uniform(0.05, 0.2), rng.uniform(-1.0, 1.0)]
            commands = np.round(commands, 6)
            # The robots' positions are the inputs; the projected points follow.
            proj = pts + d * np.column_stack([np.cos(theta), np.sin(theta)])
            xi = np.zeros((n, 2))
            for i in range(n):
                c, s = math.cos(theta[i]), math.sin(theta[i])
                v, w = commands[i]
                xi[i] = [c * v - s * d * w, s * v + c * d * w]
            xi_hat = scale_rows(xi, limit).reshape(-1)
            a, b = pairwise_qp(proj, xi_hat, ds + margins * d, gain)
            x, z = solve_cvxopt(xi_hat, a, b)
            if x is None:
                rejected += 1
                continue
            solution = np.zeros(2 * n)
            for i in range(n):
                c, s = math.cos(theta[i]), math.sin(theta[i])
                solution[2 * i] = c * x[2 * i] + s * x[2 * i + 1]
                solution[2 * i + 1] = (-s * x[2 * i] + c * x[2 * i + 1]) / d
            params = [ds, gain, limit, d, margins]
            state = np.column_stack([pts, theta])
            v_nominal = commands
        active = int(np.sum(z > 1e-8))
        active_cases += active > 0
        near_cases += kind == 'near'
        lines.append(','.join([
            'uni' if uni else 'si', str(n), fmt_in(params), str(active),
            fmt_in(state.reshape(-1)), fmt_in(np.asarray(v_nominal).reshape(-1)),
            fmt_out(solution)]))

    header = ('# Barrier-certificate QPs solved by cvxopt %s (tools/robotarium/'
              'make_barrier_fixture.py --cases %d --seed %d).\n'
              '# kind,N,safety_radius,barrier_gain,magnitude_limit,projection_distance,'
              'projection_margins,active_constraints,'
              'then N x (x,y) | N x (x,y,theta), N x nominal (vx,vy | v,omega), '
              'N x certified (vx,vy | v,omega)\n' % (
                  __import__('cvxopt').__version__, args.cases, args.seed))
    tmp = args.output + '.partial'
    with open(tmp, 'w') as f:
        f.write(header)
        f.write('\n'.join(lines) + '\n')
    os.replace(tmp, args.output)
    print('%d cases (%d with active constraints, %d near-collision), %d rejected -> %s' % (
        len(lines), active_cases, near_cases, rejected, args.output), file=sys.stderr)


if __name__ == '__main__':
    main()
