"""herdbench.solvers, Problem and solve."""
import numpy as np
import pytest

import herdbench


def test_solvers_lists_every_backend_with_capabilities():
    names = {s["name"]: s for s in herdbench.solvers()}
    assert {"lm", "lm-adaptive", "eigen-hybrid"} <= set(names)
    assert names["lm"]["available"] is True
    assert names["lm"]["capabilities"]["bounds"] is True
    assert names["eigen-hybrid"]["capabilities"]["bounds"] is False


def test_problem_residual_and_jacobian_agree():
    p = herdbench.Problem("paper/table1-inverse")
    assert (p.num_equations, p.num_unknowns) == (10, 10)
    assert p.t == 0.0 and p.x.shape == (10,) and p.u0.shape == (10,)
    u = p.u0 + 0.1
    h, J = p.residual(u), p.jacobian(u)
    assert h.shape == (10,) and J.shape == (10, 10)
    step = 1e-6
    for j in range(10):
        e = np.zeros(10)
        e[j] = step
        column = (p.residual(u + e) - p.residual(u - e)) / (2 * step)
        assert np.allclose(column, J[:, j], rtol=1e-5, atol=1e-7)


def test_problem_at_a_given_state_and_time():
    p = herdbench.Problem("paper/fig4-time-varying", t=2.5)
    assert p.t == 2.5
    x = p.x + 0.2
    q = herdbench.Problem("paper/fig4-time-varying", t=2.5, x=x)
    assert np.array_equal(q.x, x)
    assert not np.array_equal(p.residual(p.u0), q.residual(q.u0))


def test_solve_finds_a_root_and_reports_it():
    p = herdbench.Problem("paper/table1-inverse")
    report = herdbench.solve(p, p.u0, "lm-adaptive",
                             {"max_iterations": 200, "residual_tolerance": 1e-10})
    assert report.converged, report
    assert report.stopped_by == "residual"
    assert report.residual <= 1e-10
    assert np.linalg.norm(p.residual(report.u)) == pytest.approx(report.residual)
    assert report.iterations > 0 and report.residual_evaluations > 0


def test_backend_options_are_passed_and_checked():
    p = herdbench.Problem("paper/table1-inverse")
    report = herdbench.solve(p, p.u0, "lm", {"lambda": 0.1, "max_iterations": 5})
    assert report.iterations <= 5
    with pytest.raises(ValueError, match="no_such_option"):
        herdbench.solve(p, p.u0, "lm", {"no_such_option": 1})
    with pytest.raises(ValueError, match="lambda"):
        herdbench.solve(p, p.u0, "lm", {"lambda": -1})


@pytest.mark.parametrize("call, words", [
    (lambda p: herdbench.solve(p, p.u0[:4], "lm"), ["u0", "10"]),
    (lambda p: herdbench.solve(p, p.u0, "no-such-solver"), ["no-such-solver"]),
    (lambda p: herdbench.solve(p, p.u0, "lm", {"profile": "fast"}), ["profile"]),
    (lambda p: herdbench.solve(p, p.u0, "lm", {"max_iterations": 0}), ["max_iterations"]),
    (lambda p: p.residual(np.zeros(3)), ["u", "10"]),
    (lambda p: herdbench.Problem("paper/table1-inverse", x=np.zeros(3)), ["x", "10"]),
])
def test_bad_input_is_a_value_error(call, words):
    p = herdbench.Problem("paper/table1-inverse")
    with pytest.raises(ValueError) as error:
        call(p)
    for word in words:
        assert word in str(error.value)
