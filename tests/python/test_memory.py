"""smart.Memory: the fuzzy-ART memory trained from Python, read by `smart saliency --memory`."""
import pytest

import smart
from conftest import last_json


@pytest.fixture(scope="module")
def image_file(run_smart, table_top, tmp_path_factory):
    out = tmp_path_factory.mktemp("render")
    run_smart("render", "--scene", table_top, "--out", out, "--joints", "0.05,0,0,0")
    return str(out / "left.png")


def test_a_preferred_region_comes_earlier_and_the_file_means_the_same_to_smart(
        run_smart, image_file, tmp_path):
    image = smart.read_image(image_file)
    bottom_up = smart.saliency_map(image, regions=5)["regions"]
    fourth = bottom_up[3]
    memory = smart.Memory()
    first = memory.train_at(image, fourth["x"], fourth["y"], "prefer")
    assert first["recruited"] and first["category"] == 0
    assert memory.preferred_categories == 1 and memory.refused_categories == 0
    verdict = memory.judge_at(image, fourth["x"], fourth["y"])
    assert verdict["preferred"]["category"] == 0 and verdict["preferred"]["match"] > 0.97
    assert verdict["gain"] > 1

    modulated = smart.saliency_map(image, regions=5, memory=memory)["regions"]
    at = [r for r in modulated if abs(r["x"] - fourth["x"]) < 8 and abs(r["y"] - fourth["y"]) < 8]
    assert at and at[0]["rank"] < 4  # reinforced: attended earlier than bottom-up

    path = tmp_path / "prefer.art"
    memory.save(str(path))
    cli = last_json(run_smart("saliency", image_file, "--memory", path))["regions"]
    reloaded = smart.saliency_map(image, regions=5, memory=smart.Memory(path))["regions"]
    for ours, theirs in zip(reloaded, cli):
        assert round(ours["x"], 2) == pytest.approx(theirs["x"], abs=0.006)
        assert round(ours["y"], 2) == pytest.approx(theirs["y"], abs=0.006)
    assert [r["rank"] for r in reloaded] == [r["rank"] for r in cli]
    assert [(round(r["x"]), round(r["y"])) for r in reloaded] == \
        [(round(r["x"]), round(r["y"])) for r in modulated]


def test_a_refused_region_is_inhibited(image_file):
    image = smart.read_image(image_file)
    top = smart.saliency_map(image, regions=1)["regions"][0]
    memory = smart.Memory()
    memory.train_at(image, top["x"], top["y"], "refuse")
    assert memory.judge_at(image, top["x"], top["y"])["gain"] < 1
    first = smart.saliency_map(image, regions=1, memory=memory)["regions"][0]
    assert (abs(first["x"] - top["x"]) > 8 or abs(first["y"] - top["y"]) > 8)


def test_bad_arguments(image_file, tmp_path):
    image = smart.read_image(image_file)
    memory = smart.Memory()
    with pytest.raises(ValueError, match="decision"):
        memory.train_at(image, 10, 10, "like")
    with pytest.raises(ValueError, match="inside"):
        memory.judge_at(image, -1, 10)
    bad = tmp_path / "bad.art"
    bad.write_bytes(b"not a memory")
    with pytest.raises(smart.SmartError, match="bad.art"):
        smart.Memory(bad)
