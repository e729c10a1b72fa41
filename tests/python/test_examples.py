"""The example of docs/python.md runs and writes its figure."""
import os
import subprocess
import sys

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "python",
                       "examples", "table1.py")


def test_table1_example_prints_four_rows_and_plots(tmp_path):
    out = tmp_path / "table1.png"
    done = subprocess.run([sys.executable, EXAMPLE, str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.strip().splitlines()
    assert len(lines) == 5  # the header and one row per run
    assert lines[1].startswith("inverse, implicit lm")
    assert out.stat().st_size > 10_000
    with open(out, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
