"""Shared helpers of the Python module's tests: the command line of the
same build (HERDBENCH_CLI, set by CTest) to compare with."""
import os
import subprocess

import pytest


@pytest.fixture
def cli():
    path = os.environ.get("HERDBENCH_CLI")
    if not path:
        pytest.skip("HERDBENCH_CLI is not set (CTest sets it)")

    def run(*args):
        return subprocess.run([path, *args], capture_output=True, text=True)
    return run
