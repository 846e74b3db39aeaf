"""smart.stereo_landmarks against `smart stereo` on the same pair."""
import pytest

import smart
from conftest import last_json


@pytest.fixture(scope="module")
def pair(run_smart, table_top, tmp_path_factory):
    out = tmp_path_factory.mktemp("pair")
    run_smart("render", "--scene", table_top, "--out", out)  # eyes parallel: a fixed pair
    return str(out / "left.png"), str(out / "right.png")


def test_landmarks_equal_the_command_lines(run_smart, pair):
    left, right = pair
    cli = last_json(run_smart("stereo", "--left", left, "--right", right, "--hfov", 50))
    ours = smart.stereo_landmarks(smart.read_image(left), smart.read_image(right), hfov=50)
    assert len(ours["landmarks"]) == len(cli["landmarks"]) >= 2
    assert ours["rejected_candidates"] == cli["rejected_candidates"]
    for o, c in zip(ours["landmarks"], cli["landmarks"]):
        assert o["master"] == c["master"]
        for key in ("left", "right"):
            assert [round(v, 2) for v in o[key]] == pytest.approx(c[key], abs=0.006)
        assert round(o["depth_m"], 4) == pytest.approx(c["depth_m"], abs=6e-5)
        assert round(o["disparity_px"], 3) == pytest.approx(c["disparity_px"], abs=6e-4)
        assert o["depth_m"] > 0.3  # the table's objects, in front of the head


def test_bad_pairs(pair):
    left = smart.read_image(pair[0])
    with pytest.raises(ValueError, match="one size"):
        smart.stereo_landmarks(left, left[:120].copy())
    with pytest.raises(ValueError, match="landmarks"):
        smart.stereo_landmarks(left, left, landmarks=0)
    with pytest.raises(smart.SmartError, match="missing.yml"):
        smart.stereo_landmarks(left, left, calibration="missing.yml")


def test_a_pair_rectified_by_its_calibration_gives_the_command_lines_landmarks(run_smart, pair):
    # A calibration of the "typical" camera pair at 320x240, as smart calibrate writes one.
    calibration = smart.project_dir() + "/tests/fuzz/corpus/calibration_file/typical.yml"
    left, right = pair
    cli = last_json(run_smart("stereo", "--left", left, "--right", right, "--calibration",
                              calibration))
    ours = smart.stereo_landmarks(smart.read_image(left), smart.read_image(right),
                                  calibration=calibration)
    assert ours["baseline_m"] == pytest.approx(cli["baseline_m"], rel=1e-12)
    assert ours["hfov_deg"] == pytest.approx(cli["hfov_deg"], rel=1e-12)
    assert [[round(v, 2) for v in o["left"]] for o in ours["landmarks"]] == \
        [c["left"] for c in cli["landmarks"]]
