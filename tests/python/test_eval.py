"""smart.eval_vergence against `smart eval vergence` on the same work."""
import json

import pytest

import smart

WALL = {"wall_s", "frames_per_wall_s", "ms_per_stage"}  # wall-clock figures


def without_wall_times(value):
    """The summary with every wall-clock figure removed (the only ones that may differ)."""
    if isinstance(value, dict):
        return {k: without_wall_times(v) for k, v in value.items()
                if k not in WALL and "wall" not in k}
    if isinstance(value, list):
        return [without_wall_times(v) for v in value]
    return value


def test_summary_equals_the_command_lines(run_smart, table_top, tmp_path):
    run_smart("eval", "vergence", "--scene", table_top, "--fixations", 3, "--out", tmp_path / "cli")
    with open(tmp_path / "cli" / "summary.json") as f:
        cli = json.load(f)
    seen = []
    ours = smart.eval_vergence(scene_files=[table_top], fixations=3, out=tmp_path / "py",
                               progress=lambda i, n, scene: seen.append((i, n)))
    assert without_wall_times(ours) == without_wall_times(cli)
    assert seen == [(1, 1)]
    assert (tmp_path / "py" / "summary.json").exists()
    assert ours["fixations"] == 3


def test_bad_arguments():
    with pytest.raises(ValueError, match="fixations"):
        smart.eval_vergence(fixations=0)
    with pytest.raises(smart.SmartError, match="nowhere.xml"):
        smart.eval_vergence(scene_files=["nowhere.xml"])


def cli_json(run_smart, *args):
    """The JSON line `smart eval ...` prints."""
    return json.loads(run_smart(*args).strip().splitlines()[-1])


def test_table1_equals_the_command_lines(run_smart, tmp_path):
    cli = cli_json(run_smart, "eval", "table1", "--images", 2, "--out", tmp_path / "cli")
    calls = []
    ours = smart.eval_table1(images=2, out=tmp_path / "py", progress=lambda i, n: calls.append(n))
    assert without_wall_times(ours) == without_wall_times(cli)
    assert calls and set(calls) == {2}
    assert (tmp_path / "py" / "table1.md").exists()


def test_table2_equals_the_command_lines(run_smart, tmp_path):
    cli = cli_json(run_smart, "eval", "table2", "--train", 4, "--test", 2, "--out", tmp_path)
    ours = smart.eval_table2(train=4, test=2)
    assert without_wall_times(ours) == without_wall_times(cli)


def test_popout_equals_the_command_lines(run_smart, tmp_path):
    cli = cli_json(run_smart, "eval", "popout", "--scenes", 1, "--fixations", 2, "--out", tmp_path)
    ours = smart.eval_popout(scenes=1, fixations=2)
    assert without_wall_times(ours) == without_wall_times(cli)


def test_bad_evaluation_arguments():
    with pytest.raises(smart.SmartError):
        smart.eval_table1(images=0)
    with pytest.raises(smart.SmartError, match="model"):
        smart.eval_table1(images=1, models=["itti"])
    with pytest.raises(smart.SmartError):
        smart.eval_popout(scenes=1, fixations=0)
