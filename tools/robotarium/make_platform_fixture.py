#!/usr/bin/python3
"""Writes tests/data/robotarium/platform_fixture.csv: what each Robotarium
platform's certificates and mappings return on seeded configurations, for
the tests of robot.platform (tests/robotarium/platform_fixture_test.cc).

robotarium-python: the Robotarium Python simulator's own functions, imported
from a checkout given on the command line (--simulator PATH, the folder that
holds the `rps` package), called on every case:
  python-si          rps.utilities.barrier_certificates.
                     create_si_barrier_certificate()(dxi, x)
  python-uni         ...create_uni_barrier_certificate()(dxu, poses)
  python-projection  rps.utilities.transformations.
                     create_si_to_uni_dynamics()(dxi, poses)
  python-near-identity  ...create_si_to_uni_mapping()[0](dxi, poses)
with their default arguments. The simulator solves its QPs with cvxopt at
reltol = feastol = 1e-2; this script tightens cvxopt's options after the
import (the simulator's own functions still build and solve every QP), so
the fixture holds the exact solutions of the simulator's formulation.

robotarium-matlab: the MATLAB simulator's QPs (create_si_barrier_certificate.m:
the pair rows only; create_uni_barrier_certificate.m: each projected velocity
scaled to 0.2 m/s first, D = D_s + 2d) with the authors' values D_s = 0.14 m,
gain 30, d = 0.05 m, solved with cvxopt to tight tolerances:
  matlab-si, matlab-uni

Cases: N = 4..8 robots in the arena's clipping box, spread out or clustered,
most with a pair at 0.97-1.15 x the certificate's safety distance (for the
unicycle certificates, between the projected points); nominal speeds up to
0.3 m/s (above the 0.2 m/s limit), angular speeds up to 3.6 rad/s. Inputs are
written rounded to 1e-6 (exact decimal inputs for both sides), outputs with
17 significant digits. A case whose QP cvxopt cannot solve tightly is drawn
again.

Usage: tools/robotarium/make_platform_fixture.py --simulator PATH
       [--commit HASH] [--cases 320] [--seed 20261225]
       [--output tests/data/robotarium/platform_fixture.csv]
--commit records the simulator's commit in the header (default: asked from
git in PATH).
"""

import argparse
import math
import os
import subprocess
import sys
import warnings

import numpy as np

sys.dont_write_bytecode = True
# The QP set-up and the tight cvxopt solve of the older fixture script.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_barrier_fixture import pairwise_qp, solve_cvxopt  # noqa: E402

BOX_X = 1.5
BOX_Y = 0.9
MATLAB_SAFETY = 0.14
MATLAB_GAIN = 30.0
PROJECTION = 0.05
LIMIT = 0.2


def tighten(options):
    options['show_progress'] = False
    options['abstol'] = 1e-13
    options['reltol'] = 1e-13
    options['feastol'] = 1e-13
    options['maxiters'] = 200
    options['refinement'] = 3


def positions(rng, n, distance):
    """n points in the clipping box, at least 0.03 m apart; most cases put
    one pair at 0.97-1.15 x `distance`."""
    near = rng.uniform() < 0.7
    for _ in range(1000):
        if rng.uniform() < 0.4:
            pts = np.column_stack([rng.uniform(-BOX_X, BOX_X, n),
                                   rng.uniform(-BOX_Y, BOX_Y, n)])
        else:
            radius = rng.uniform(0.15, 0.45) * math.sqrt(n)
            centre = np.array([rng.uniform(-0.9, 0.9), rng.uniform(-0.5, 0.5)])
            pts = centre + rng.uniform(-radius, radius, size=(n, 2)) * [1.0, 0.7]
        if near:
            i, j = rng.choice(n, size=2, replace=False)
            angle = rng.uniform(-math.pi, math.pi)
            pts[j] = pts[i] + distance * rng.uniform(0.97, 1.15) * np.array(
                [math.cos(angle), math.sin(angle)])
        pts = np.round(pts, 6)
        inside = np.all(np.abs(pts[:, 0]) <= BOX_X) and np.all(np.abs(pts[:, 1]) <= BOX_Y)
        gaps = [np.linalg.norm(pts[a] - pts[b]) for a in range(n) for b in range(a + 1, n)]
        if inside and min(gaps) > 0.03:
            return pts
    raise RuntimeError('could not place the robots')


def velocities(rng, pts):
    """Nominal planar velocities up to 0.3 m/s, most towards other robots."""
    n = pts.shape[0]
    v = np.zeros((n, 2))
    for i in range(n):
        speed = rng.uniform(0.0, 0.3)
        if rng.uniform() < 0.7:
            direction = pts[rng.integers(n)] - pts[i]
            if np.linalg.norm(direction) < 1e-9:
                direction = rng.normal(size=2)
        else:
            direction = rng.normal(size=2)
        v[i] = speed * direction / np.linalg.norm(direction)
    return np.round(v, 6)


def headings(rng, pts):
    """Headings, half of them towards the robots' centre."""
    centre = pts.mean(axis=0)
    theta = rng.uniform(-math.pi, math.pi, pts.shape[0])
    for i in range(pts.shape[0]):
        if rng.uniform() < 0.5:
            theta[i] = math.atan2(centre[1] - pts[i][1], centre[0] - pts[i][0])
    return np.round(theta, 6)


def commands(rng, n):
    return np.round(np.column_stack([rng.uniform(-0.3, 0.3, n),
                                     rng.uniform(-3.6, 3.6, n)]), 6)


def matlab_si(pts, v):
    a, b = pairwise_qp(pts, v.reshape(-1), MATLAB_SAFETY, MATLAB_GAIN)
    return solve_cvxopt(v.reshape(-1), a, b)[0]


def matlab_uni(pts, theta, cmd):
    d = PROJECTION
    proj = pts + d * np.column_stack([np.cos(theta), np.sin(theta)])
    xi = np.zeros_like(pts)
    for i in range(pts.shape[0]):
        c, s = math.cos(theta[i]), math.sin(theta[i])
        xi[i] = [c * cmd[i][0] - s * d * cmd[i][1], s * cmd[i][0] + c * d * cmd[i][1]]
        norm = np.linalg.norm(xi[i])
        if norm > LIMIT:
            xi[i] *= LIMIT / norm
    a, b = pairwise_qp(proj, xi.reshape(-1), MATLAB_SAFETY + 2 * d, MATLAB_GAIN)
    x = solve_cvxopt(xi.reshape(-1), a, b)[0]
    if x is None:
        return None
    out = np.zeros(2 * pts.shape[0])
    for i in range(pts.shape[0]):
        c, s = math.cos(theta[i]), math.sin(theta[i])
        out[2 * i] = c * x[2 * i] + s * x[2 * i + 1]
        out[2 * i + 1] = (-s * x[2 * i] + c * x[2 * i + 1]) / d
    return out


def fmt_in(values):
    return ','.join('%.6f' % v for v in np.asarray(values).reshape(-1))


def fmt_out(values):
    return ','.join('%.17g' % v for v in np.asarray(values).reshape(-1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--simulator', required=True,
                        help='checkout of the Robotarium Python simulator '
                             '(the folder that holds rps/)')
    parser.add_argument('--commit', default='')
    parser.add_argument('--cases', type=int, default=320)
    parser.add_argument('--seed', type=int, default=20261225)
    parser.add_argument('--output', default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), '..', '..', 'tests', 'data',
        'robotarium', 'platform_fixture.csv'))
    args = parser.parse_args()
    if not os.path.isdir(os.path.join(args.simulator, 'rps')):
        parser.error('--simulator: expected a folder holding the rps package, got '
                     + args.simulator)
    commit = args.commit
    if not commit:
        try:
            commit = subprocess.run(['git', '-C', args.simulator, 'rev-parse', 'HEAD'],
                                    capture_output=True, text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            parser.error('--commit: the simulator folder is not a git checkout; '
                         'give its commit')
    import matplotlib
    matplotlib.use('Agg')
    sys.path.insert(0, os.path.abspath(args.simulator))
    from rps.utilities import barrier_certificates, transformations
    tighten(barrier_certificates.options)
    from cvxopt import solvers
    tighten(solvers.options)
    warnings.simplefilter('error')  # a failed QP must not pass as zeros

    si = barrier_certificates.create_si_barrier_certificate()
    uni = barrier_certificates.create_uni_barrier_certificate()
    projection = transformations.create_si_to_uni_dynamics()
    near_identity, _ = transformations.create_si_to_uni_mapping()

    rng = np.random.default_rng(args.seed)
    lines = []
    counts = {}
    kinds = ['python-si', 'python-uni', 'python-projection', 'python-near-identity',
             'matlab-si', 'matlab-uni']
    for kind in kinds:
        made = 0
        while made < args.cases:
            n = int(rng.integers(4, 9))
            unicycle = kind in ('python-uni', 'matlab-uni')
            python = kind.startswith('python')
            distance = ((0.15 if python else MATLAB_SAFETY) + (2 * PROJECTION if unicycle else 0))
            pts = positions(rng, n, distance)
            theta = headings(rng, pts)
            try:
                if kind == 'python-si':
                    v = velocities(rng, pts)
                    out = si(v.T.copy(), pts.T.copy()).T
                elif kind == 'python-uni':
                    v = commands(rng, n)
                    out = uni(v.T.copy(), np.vstack([pts.T, theta])).T
                elif kind == 'python-projection':
                    v = velocities(rng, pts)
                    out = projection(v.T.copy(), np.vstack([pts.T, theta])).T
                elif kind == 'python-near-identity':
                    v = velocities(rng, pts)
                    out = near_identity(v.T.copy(), np.vstack([pts.T, theta])).T
                elif kind == 'matlab-si':
                    v = velocities(rng, pts)
                    out = matlab_si(pts, v)
                else:
                    v = commands(rng, n)
                    out = matlab_uni(pts, theta, v)
            except (Warning, ValueError, ArithmeticError):
                out = None
            if out is None:
                continue
            lines.append(','.join([kind, str(n), fmt_in(pts), fmt_in(theta), fmt_in(v),
                                   fmt_out(out)]))
            made += 1
        counts[kind] = made

    import cvxopt
    header = ('# Robotarium platforms: the Python simulator\'s own certificate and mapping '
              'functions (robotarium_python_simulator commit %s) and the MATLAB '
              'simulator\'s QPs, solved by cvxopt %s to tight tolerances '
              '(tools/robotarium/make_platform_fixture.py --cases %d --seed %d).\n'
              '# kind,N,then N x (x,y) positions, N headings, N x nominal (vx,vy for si, '
              'projection, near-identity; v,omega for uni), N x output (vx,vy for si; '
              'v,omega otherwise)\n' % (commit, cvxopt.__version__, args.cases, args.seed))
    tmp = args.output + '.partial'
    with open(tmp, 'w') as f:
        f.write(header)
        f.write('\n'.join(lines) + '\n')
    os.replace(tmp, args.output)
    print(', '.join('%s %d' % (k, counts[k]) for k in kinds) + ' -> ' + args.output,
          file=sys.stderr)


if __name__ == '__main__':
    main()
