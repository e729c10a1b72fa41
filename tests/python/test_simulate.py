"""herdbench.simulate: the command line's runs, files and errors."""
import json
import os

import numpy as np
import pytest

import herdbench


# Wall times differ from run to run, and so does the count of samples whose
# solve took longer than T (on a loaded machine, e.g. ctest -j); everything
# else is the same bytes.
TIMED_COLUMNS = {"solve_time_s"}
TIMED_KEYS = {"tau_mean_s", "tau_std_s", "deadline_misses"}


def without_timings(folder):
    lines = (folder / "trajectory.csv").read_text().splitlines()
    header = lines[0].split(",")
    keep = [i for i, name in enumerate(header) if name not in TIMED_COLUMNS]
    csv = [",".join(row.split(",")[i] for i in keep) for row in lines]
    summary = json.loads((folder / "summary.json").read_text())
    return csv, {k: v for k, v in summary.items() if k not in TIMED_KEYS}


def test_table1_inverse_matches_the_command_line(cli, tmp_path):
    run = herdbench.simulate("paper/table1-inverse", solver="lm")
    assert run.summary["final_error_max"] == pytest.approx(0.02279, abs=5e-6)
    out = tmp_path / "cli"
    done = cli("simulate", "paper/table1-inverse", "--solver", "lm",
               "--out", str(out))
    assert done.returncode == 0, done.stderr
    run.save(tmp_path / "py")
    ours, theirs = without_timings(tmp_path / "py"), without_timings(out)
    assert ours[0] == theirs[0]  # every trajectory.csv row, column by column
    assert ours[1] == theirs[1]  # every summary.json key
    assert list(run.summary) == list(json.loads((out / "summary.json").read_text()))
    line = run.line.split(" tau_mean=")[0]
    assert done.stdout.startswith(line)


def test_save_writes_the_runs_bytes(tmp_path):
    run = herdbench.simulate("paper/table1-inverse", solver="lm",
                             overrides={"duration": 0.5})
    run.save(tmp_path)
    for name in ("trajectory.csv", "summary.json"):
        assert (tmp_path / name).read_bytes() == run._files[name]


def test_trajectory_is_a_dict_of_arrays_by_csv_column():
    run = herdbench.simulate("paper/table1-inverse", solver="lm",
                             overrides={"duration": 1})
    t = run.trajectory
    steps = 100  # 1 s at T = 10 ms, plus the final row
    assert len(t["t"]) == steps + 1
    assert t["t"].dtype == np.float64 and t["t"][-1] == pytest.approx(1.0)
    assert t["iterations"].dtype == np.int64
    assert t["status"][-1] == "end"
    assert {"p1_x", "p5_y", "h1_x", "h5_y", "r1_x", "residual", "root_jump"} <= set(t)
    assert np.isnan(t["residual"][-1])


def test_overrides_apply_in_order_after_the_shorthands():
    run = herdbench.simulate("paper/table1-inverse", solver="lm",
                             overrides={"solver.name": "lm-adaptive",
                                        "duration": 0.5, "T": 0.02})
    assert run.summary["solver"] == "lm-adaptive"
    assert len(run.trajectory["t"]) == 26


def test_explicit_design():
    run = herdbench.simulate("paper/table1-exponential", controller="explicit",
                             integrator="rk4", overrides={"duration": 1})
    assert run.summary["controller"] == "explicit"
    assert run.summary["integrator"] == "rk4"


def test_bad_override_raises_the_command_lines_message(cli, tmp_path):
    with pytest.raises(ValueError) as error:
        herdbench.simulate("paper/table1-inverse", overrides={"T": -1})
    message = str(error.value)
    assert "field 'T'" in message and "expected a finite number > 0" in message
    done = cli("simulate", "paper/table1-inverse", "--set", "T=-1",
               "--out", str(tmp_path / "x"))
    assert done.returncode == 2
    assert message in done.stderr
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("kwargs, words", [
    ({"solver": "no-such-solver"}, ["no-such-solver"]),
    ({"overrides": {"solver.options.lambda": "abc"}}, ["solver.options.lambda"]),
    ({"overrides": {"no_such_field": 1}}, ["no_such_field"]),
    ({"overrides": [("T", 1)]}, ["overrides", "dict"]),
    ({"overrides": {"T": [1, 2]}}, ["T", "list"]),
])
def test_bad_input_is_a_value_error_naming_it(kwargs, words):
    with pytest.raises(ValueError) as error:
        herdbench.simulate("paper/table1-inverse", **kwargs)
    for word in words:
        assert word in str(error.value)


def test_unknown_scenario_is_a_value_error():
    with pytest.raises(ValueError, match="no-such-scenario"):
        herdbench.simulate("no-such-scenario")


def test_save_writes_complete_files(tmp_path):
    run = herdbench.simulate("paper/table1-inverse", solver="lm",
                             overrides={"duration": 0.2})
    run.save(tmp_path / "a")
    assert sorted(os.listdir(tmp_path / "a")) == ["summary.json", "trajectory.csv"]
    run.save(tmp_path / "a")  # again over the first: same files, nothing else
    assert sorted(os.listdir(tmp_path / "a")) == ["summary.json", "trajectory.csv"]
