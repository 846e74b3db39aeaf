"""smart.saliency_map against `smart saliency` on the same image."""
import numpy as np
import pytest

import smart
from conftest import last_json


@pytest.fixture(scope="module")
def image_file(run_smart, table_top, tmp_path_factory):
    out = tmp_path_factory.mktemp("render")
    run_smart("render", "--scene", table_top, "--out", out, "--joints", "0.05,0,0,0")
    return str(out / "left.png")


@pytest.mark.parametrize("model", ["ico", "icos", "icos-ica"])
def test_regions_equal_the_command_lines(run_smart, image_file, model):
    cli = last_json(run_smart("saliency", image_file, "--model", model, "--regions", 5))
    result = smart.saliency_map(smart.read_image(image_file), model=model, regions=5)
    assert result["model"] == cli["model"] == model
    assert len(result["regions"]) == len(cli["regions"]) == 5
    for ours, theirs in zip(result["regions"], cli["regions"]):
        assert ours["rank"] == theirs["rank"]
        for key, per in (("x", 100), ("y", 100), ("radius", 100), ("saliency", 1e5)):
            assert round(ours[key] * per) / per == pytest.approx(theirs[key], abs=0.5 / per), key


def test_maps_are_float32_at_a_quarter_of_the_image_without_a_copy(image_file):
    image = smart.read_image(image_file)
    result = smart.saliency_map(image)
    for name in ("I", "C", "O", "S", "SM"):
        m = result[name]
        assert m.dtype == np.float32 and m.shape == (60, 80), name
        assert not m.flags["OWNDATA"]
        assert np.isfinite(m).all()
    assert result["SM"].max() > 0
    # A grey image is taken as well.
    grey = np.ascontiguousarray(image[..., 1])
    assert len(smart.saliency_map(grey, regions=3)["regions"]) == 3


def test_bad_images_raise_value_errors(image_file):
    image = smart.read_image(image_file)
    with pytest.raises(ValueError, match="uint8"):
        smart.saliency_map(image.astype(np.float32))
    with pytest.raises(ValueError, match="shape"):
        smart.saliency_map(np.zeros((64, 64, 4), np.uint8))
    with pytest.raises(ValueError, match="C-contiguous"):
        smart.saliency_map(image[:, ::2])
    with pytest.raises(ValueError, match="at least 16"):
        smart.saliency_map(np.zeros((8, 8, 3), np.uint8))
    with pytest.raises(ValueError, match="regions"):
        smart.saliency_map(image, regions=-1)
    with pytest.raises(smart.SmartError, match="model"):
        smart.saliency_map(image, model="itti")
    with pytest.raises(smart.SmartError):
        smart.saliency_map(image, config={"saliency": {"no_such_key": 1}})
