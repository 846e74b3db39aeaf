"""pytest fixtures for the Python module's tests (ctest Python.*, label python_nosan).

ctest sets PYTHONPATH to the build tree's python folder, SMART_HOME to the project and
SMART_BINARY to the smart binary of the same build, whose output the tests compare with.
"""
import json
import os
import subprocess

import pytest

HOME = os.environ.get("SMART_HOME", os.path.normpath(os.path.join(os.path.dirname(__file__), "../..")))


@pytest.fixture(scope="session")
def smart_binary():
    path = os.environ.get("SMART_BINARY")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("SMART_BINARY must name the smart binary of this build (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def run_smart(smart_binary):
    def run(*args):
        done = subprocess.run([smart_binary, *map(str, args)], capture_output=True, text=True,
                              timeout=300)
        assert done.returncode == 0, done.stderr
        return done.stdout
    return run


@pytest.fixture(scope="session")
def table_top():
    return os.path.join(HOME, "scenes", "table_top.xml")


def last_json(text):
    """The last line of `text` that is a JSON object."""
    for line in reversed(text.strip().splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    raise AssertionError("no JSON line in:\n" + text)
