"""SMART: active stereo vision with a stereo saliency map, from Python (docs/PYTHON.md).

The C++ core is in smart._smart: Head (the simulated head), saliency_map (the bottom-up maps and
scan path of an image) and SmartError. smart.envs holds the Gymnasium-style environments.
Images are NumPy arrays that share the C++ buffers: colour (H, W, 3) uint8 in BGR order, top row
first (``image[..., ::-1]`` is RGB, a view without a copy), depth (H, W) float32 metres along the
optical axis, segmentation (H, W) uint16 object ids (0: no object).
"""
import json as _json
import os as _os

from ._smart import ClosedLoop as _ClosedLoop
from ._smart import Head as _Head
from ._smart import Memory as _Memory
from ._smart import eval_popout as _eval_popout
from ._smart import eval_table1 as _eval_table1
from ._smart import eval_table2 as _eval_table2
from ._smart import eval_vergence as _eval_vergence
from ._smart import SmartError, joint_names, project_dir, read_image
from ._smart import saliency_map as _saliency_map
from ._smart import stereo_landmarks as _stereo_landmarks

__all__ = ["ClosedLoop", "Head", "Memory", "SmartError", "default_scene", "eval_popout", "eval_table1",
           "eval_table2", "eval_vergence",
           "joint_names", "project_dir", "read_image", "saliency_map", "stereo_landmarks"]


def default_scene():
    """The scene `smart run` uses by default: scenes/table_top.xml of the project."""
    return _os.path.join(project_dir(), "scenes", "table_top.xml")


def _config_args(config):
    """A configuration (issue 9's keys) as a dict or a file path, for the C++ side."""
    if config is None:
        return "", ""
    if isinstance(config, (str, _os.PathLike)):
        return "", _os.fspath(config)
    if isinstance(config, dict):
        return _json.dumps(config), ""
    raise TypeError("config: expected a dict or a file path, got " + type(config).__name__)


def Head(scene=None, width=0, height=0, baseline=0.0, camera="",
         channels=("color", "depth", "segmentation"), config=None):
    """The simulated head on `scene` (an MJCF file that includes models/smart_head.xml).

    width, height, baseline: 0 takes the configuration's (320, 240, 0.12 m by default);
    camera: ideal, typical, harsh or a JSON file of camera.model's keys; channels: what render()
    draws (segmentation costs one more pass); config: a dict or file of issue 9's keys.
    """
    config_json, config_file = _config_args(config)
    return _Head(_os.fspath(scene or default_scene()), width, height, baseline, camera,
                 list(channels), config_json, config_file)


def Memory(path=None, config=None):
    """The top-down memory of preferred and refused regions (fuzzy ART, paper section 2.3).

    path: a memory file (`smart train`, `smart view`) to load; None: an empty one with the
    configuration's fuzzy-ART settings. train_at(image, x, y, "prefer" | "refuse") learns the
    region of the scan path's IOR radius around (x, y) and returns the resonance (category,
    choice of Eq. 2, match of Eq. 3, recruited); judge_at(image, x, y) gives both memories'
    resonance and the gain the region gets; save(path) writes a file `smart` reads. Pass it to
    saliency_map(..., memory=m) for the scan path it modulates.
    """
    config_json, config_file = _config_args(config)
    return _Memory(_os.fspath(path) if path is not None else "", config_json, config_file)


def saliency_map(image, model="", regions=5, filters="", config=None, memory=None):
    """The bottom-up saliency maps and scan path of `image` (uint8, (H, W, 3) BGR or (H, W)).

    Returns a dict: I, C, O, S, SM (float32 maps at 1/4 of the image), model, and regions (the
    first `regions` attended regions: rank, x, y in image pixels, radius, saliency), the same
    as `smart saliency IMAGE --model MODEL --regions N` prints; with memory (a smart.Memory), the
    scan path it modulates, as `--memory FILE` does.
    """
    config_json, config_file = _config_args(config)
    return _saliency_map(image, model, regions, _os.fspath(filters), config_json, config_file,
                         memory)


def ClosedLoop(scene=None, width=0, height=0, camera="", model="", seed=0, config=None):
    """The closed loop (attention, stereo, vergence) on the simulated head, as `smart run` runs it.

    step() runs one control frame and returns its events; run(fixations, max_frames=0) runs
    until `fixations` fixations and returns {"events", "summary"}. Events are the dicts of the
    lines `smart run --log` writes (event "fixation" with its ground truth under "gt", or
    "rejected"); seed: `smart run --seed`'s start pose (0: all joints at zero).
    """
    config_json, config_file = _config_args(config)
    return _ClosedLoop(_os.fspath(scene or default_scene()), width, height, camera, model, seed,
                       config_json, config_file)


def eval_vergence(scenes=20, seed=1, fixations=5, max_frames=500, scene_files=(), model="",
                  camera="", config=None, out=None, progress=None):
    """`smart eval vergence` as a function: its summary.json as a dict.

    scenes generated from `seed` besides the hand-made ones, or only `scene_files`; out: a folder
    for summary.json, results.md and the plots (None: nothing written); progress(i, n, scene)
    after each scene.
    """
    config_json, config_file = _config_args(config)
    return _eval_vergence(scenes, seed, fixations, max_frames, [_os.fspath(f) for f in scene_files],
                          model, camera, config_json, config_file,
                          _os.fspath(out) if out is not None else "", progress)


def stereo_landmarks(left, right, baseline=0.0, hfov=50.0, landmarks=5, calibration="", model="",
                     config=None):
    """`smart stereo`: the verified landmarks of a fixed pair of photographs (section 3.1).

    left, right: (H, W, 3) uint8 BGR of one size, parallel cameras `baseline` m apart (0: the
    configuration's) with a horizontal field of view of `hfov` degrees, or any pair rectified by
    its `calibration` file (whose focal length and baseline are then used). Returns a dict: the
    landmarks (master eye, left and right pixel, disparity, depth, NCC, saliency, stereo
    saliency), focal_px, baseline_m, hfov_deg and how many candidates were rejected.
    """
    config_json, config_file = _config_args(config)
    return _stereo_landmarks(left, right, baseline, hfov, landmarks, _os.fspath(calibration),
                             model, config_json, config_file)


def _out(out):
    return _os.fspath(out) if out is not None else ""


def eval_table1(images=300, seed=1, objects=8, models=(), busy_background=True, camera="",
                calibration="", config=None, out=None, progress=None):
    """`smart eval table1` (Table 1: object-preferable attention) as a function: its JSON.

    models: among ico, icos, icos-ica (() for all three); the other saliency settings (ICA
    filters, figure gate, IOR shape) are the configuration's; progress(i, n) per image.
    """
    config_json, config_file = _config_args(config)
    return _eval_table1(images, seed, objects, list(models), busy_background, camera,
                        _os.fspath(calibration), config_json, config_file, _out(out), progress)


def eval_table2(train=96, test=90, seed=1, objects=8, train_regions=8, preference_margin=0.0,
                model="", camera="", calibration="", config=None, out=None, progress=None):
    """`smart eval table2` (Table 2: the preferred target first) as a function: its JSON.

    The top-down settings (retries, candidates, recognition vigilance) are the configuration's;
    preference_margin and model are `--preference-margin`'s and `--model`'s (0 and icos by
    default, whatever the configuration says, as on the command line); progress(phase, i, n).
    """
    config_json, config_file = _config_args(config)
    return _eval_table2(train, test, seed, objects, train_regions, preference_margin, model,
                        camera, _os.fspath(calibration), config_json, config_file, _out(out),
                        progress)


def eval_popout(scenes=20, seed=1, objects=8, fixations=5, model="", camera="", calibration="",
                config=None, out=None, progress=None):
    """`smart eval popout` (Fig. 14: near objects pop out) as a function: its JSON.

    tau and the master regions are the configuration's (vergence.landmark); progress(condition,
    i, n).
    """
    config_json, config_file = _config_args(config)
    return _eval_popout(scenes, seed, objects, fixations, model, camera, _os.fspath(calibration),
                        config_json, config_file, _out(out), progress)
