"""herdbench.montecarlo and herdbench.testset."""
import json

import numpy as np
import pytest

import herdbench


def test_montecarlo_rows_match_the_command_line(cli, tmp_path):
    result = herdbench.montecarlo("paper/table1-inverse", runs=3, seed=7,
                                  jobs=2, solver="lm",
                                  overrides={"duration": 2})
    assert result["runs"] == 3 and len(result["rows"]) == 3
    done = cli("montecarlo", "paper/table1-inverse", "--runs", "3", "--seed",
               "7", "--jobs", "1", "--solver", "lm", "--set", "duration=2",
               "--out", str(tmp_path))
    assert done.returncode == 0, done.stderr
    expected = json.loads((tmp_path / "montecarlo.json").read_text())
    for ours, theirs in zip(result["rows"], expected["rows"]):
        assert ours["final_error_max"] == theirs["final_error_max"]
        assert ours["success"] == theirs["success"]
    assert result["aggregate"]["success_rate"] == expected["aggregate"]["success_rate"]


def test_montecarlo_bad_settings_are_value_errors():
    with pytest.raises(ValueError, match="runs"):
        herdbench.montecarlo("paper/table1-inverse", runs=0, seed=1)
    with pytest.raises(ValueError, match="jobs"):
        herdbench.montecarlo("paper/table1-inverse", runs=1, seed=1, jobs=0)


def test_testset_problems_carry_their_verified_roots():
    problems = herdbench.testset()
    assert len(problems) == 324
    first = problems[0]
    assert first["id"] == "herd-v1/000"
    for item in problems[::40]:
        p = item["problem"]
        assert p.num_equations == 2 * item["num_evaders"]
        assert p.num_unknowns == 2 * item["num_herders"]
        assert np.linalg.norm(p.residual(item["u_star"])) <= 1e-9
        assert np.array_equal(p.u0, item["u0"])
