"""smart.ClosedLoop against `smart run --log` on the same scene and seed."""
import json

import pytest

import smart


def events_of(log_file):
    with open(log_file) as f:
        lines = [json.loads(line) for line in f]
    return [e for e in lines if e["event"] in ("fixation", "rejected")], lines[-1]


def test_events_equal_the_command_lines_log(run_smart, table_top, tmp_path):
    log = tmp_path / "run.jsonl"
    run_smart("run", "--scene", table_top, "--fixations", 3, "--seed", 2, "--log", log)
    cli_events, cli_summary = events_of(log)
    result = smart.ClosedLoop(table_top, seed=2).run(3)
    assert [e["event"] for e in result["events"]] == [e["event"] for e in cli_events]
    assert result["events"] == cli_events  # every field: pixels, depths, joints, ground truth
    for key in ("fixations", "rejections", "frames", "abandoned", "head_s"):
        assert result["summary"][key] == cli_summary[key], key
    fixations = [e for e in result["events"] if e["event"] == "fixation"]
    assert len(fixations) == 3
    assert all(f["gt"]["vergence_error_deg"] < 2 for f in fixations)


def test_stepping_frame_by_frame_makes_the_same_fixations_as_run(table_top):
    whole = smart.ClosedLoop(table_top, seed=1).run(2)["events"]
    loop = smart.ClosedLoop(table_top, seed=1)
    stepped = []
    while sum(e["event"] == "fixation" for e in stepped) < 2:
        stepped += loop.step()
        assert loop.summary()["frames"] <= 80
    assert stepped == whole
    assert len(loop.angles) == 4


def test_bad_arguments(table_top, tmp_path):
    with pytest.raises(smart.SmartError, match="missing.xml"):
        smart.ClosedLoop(str(tmp_path / "missing.xml"))
    loop = smart.ClosedLoop(table_top)
    with pytest.raises(ValueError, match="fixations"):
        loop.run(0)
    with pytest.raises(smart.SmartError, match="model"):
        smart.ClosedLoop(table_top, model="itti")
