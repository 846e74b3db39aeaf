"""smart.Head: the simulated head from Python, against `smart render` on the same scene."""
import numpy as np
import pytest

import smart

POSE = [0.1, 0.05, 0.02, -0.03]


@pytest.fixture(scope="module")
def head(table_top):
    return smart.Head(table_top)


def test_render_gives_both_eyes_as_arrays_of_the_documented_layout(head):
    head.place(POSE)
    frame = head.render()
    for eye in ("left", "right"):
        color, depth, seg = (frame[eye][k] for k in ("color", "depth", "segmentation"))
        assert color.shape == (240, 320, 3) and color.dtype == np.uint8
        assert depth.shape == (240, 320) and depth.dtype == np.float32
        assert seg.shape == (240, 320) and seg.dtype == np.uint16
        assert color.std() > 10  # a scene, not a blank
        assert np.all(depth > 0) and np.all(np.isfinite(depth))
        assert len(set(np.unique(seg)) - {0}) >= 3  # several objects in view
        camera = frame[eye]["camera"]
        assert camera["width"] == 320 and camera["fx"] > 0
        assert np.asarray(camera["world_T_camera"]).shape == (4, 4)
    # The eyes are a baseline apart.
    tl = np.asarray(frame["left"]["camera"]["world_T_camera"])[:3, 3]
    tr = np.asarray(frame["right"]["camera"]["world_T_camera"])[:3, 3]
    assert abs(np.linalg.norm(tl - tr) - head.baseline) < 0.01


def test_images_equal_what_smart_render_writes(head, run_smart, table_top, tmp_path):
    head.place(POSE)
    frame = head.render()
    run_smart("render", "--scene", table_top, "--out", tmp_path,
              "--joints", ",".join(map(str, POSE)))
    for eye in ("left", "right"):
        written = smart.read_image(str(tmp_path / (eye + ".png")))
        assert np.array_equal(written, frame[eye]["color"]), eye


def test_arrays_share_the_render_buffers_and_keep_their_frame(head):
    head.place(POSE)
    first = head.render()["left"]["color"]
    assert not first.flags["OWNDATA"]  # a view of the C++ buffer, no copy
    kept = first.copy()
    head.place([0.4, -0.1, 0.1, 0.1])
    second = head.render()["left"]["color"]
    assert not np.array_equal(second, kept)  # the view changed
    assert np.array_equal(first, kept)  # the earlier frame's array did not


def test_command_and_step_move_the_joints_towards_the_targets(head):
    head.place([0, 0, 0, 0])
    target = [0.2, 0.0, 0.05, -0.05]
    head.command(target)
    t0 = head.state()["time"]
    head.step(0.5)
    state = head.state()
    assert state["time"] == pytest.approx(t0 + 0.5, abs=0.01)
    assert np.allclose(state["angles"], target, atol=0.01)
    assert len(state["counts"]) == 4


def test_bad_input_raises_clear_exceptions(head, table_top, tmp_path):
    with pytest.raises(ValueError, match="expected 4 values"):
        head.command([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="finite"):
        head.place([0, float("nan"), 0, 0])
    with pytest.raises(ValueError, match="seconds"):
        head.step(-1)
    with pytest.raises(ValueError, match="channels"):
        smart.Head(table_top, channels=["colour"])
    with pytest.raises(smart.SmartError, match="nothing_here.xml"):
        smart.Head(str(tmp_path / "nothing_here.xml"))
    with pytest.raises(smart.SmartError, match="no_such.png"):
        smart.read_image(str(tmp_path / "no_such.png"))
    with pytest.raises(TypeError, match="config"):
        smart.Head(table_top, config=42)


def test_rendering_from_another_thread_is_refused_not_black(head):
    import threading
    caught = {}

    def render():
        try:
            head.render()
        except smart.SmartError as e:
            caught["error"] = str(e)
    thread = threading.Thread(target=render)
    thread.start()
    thread.join()
    assert "another thread" in caught.get("error", "")
    assert head.render()["left"]["color"].std() > 10  # its own thread still renders


def test_ground_truth_queries_agree_with_the_closed_loop_and_the_segmentation(head, table_top):
    fixation = next(e for e in smart.ClosedLoop(table_top).run(1)["events"]
                    if e["event"] == "fixation")
    head.place([fixation["joints"][name] for name in smart.joint_names])
    truth = head.fixation_truth()
    assert truth["object"] == fixation["gt"]["object"] == head.object_on_axis("left")
    # The event's joints are encoder readings (100000 counts a turn: 0.0036 degrees a count).
    assert truth["vergence_error_deg"] == pytest.approx(fixation["gt"]["vergence_error_deg"],
                                                        abs=0.01)
    assert truth["depth_m"] == pytest.approx(fixation["gt"]["depth_m"], abs=0.001)
    assert head.object_in_view("right", truth["object"])
    assert not head.object_in_view("right", "no_such_object")
    seg = head.render()["left"]["segmentation"]
    names = dict(head.object_ids)
    ys, xs = np.nonzero(seg == seg[120, 160])
    assert head.object_at("left", float(xs[0]), float(ys[0])) == names.get(int(seg[120, 160]), "")
    with pytest.raises(ValueError, match="eye"):
        head.object_on_axis("middle")
    with pytest.raises(ValueError, match="inside"):
        head.object_at("left", 320, 0)
