"""examples/python: each script runs headless (matplotlib's Agg) and writes its figure."""
import os
import subprocess
import sys

import pytest

from conftest import HOME

EXAMPLES = os.path.join(HOME, "examples", "python")


@pytest.mark.parametrize("script, says", [
    ("render_and_saliency.py", "wrote"),
    ("closed_loop_vergence_error.py", "5 fixations"),
    ("vergence_env_random_policy.py", "mean reward"),
])
def test_example_writes_its_figure(script, says, tmp_path):
    out = tmp_path / "figure.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), "--out", str(out)],
                          capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 0, done.stderr
    assert says in done.stdout
    with open(out, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
