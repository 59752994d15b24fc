"""The Python module against the command line (run by ctest as python_module, with the build's
motorka binary in MOTORKA and the module on PYTHONPATH; MOTORKA_VALIDATION=1 is set, and each
frame's stats count the layer's messages): the same options give the same pixels as render's PNG,
flip and error_map give compare's mean and map, reference gives --error-map's mean, bench gives
bench's rows, and bad input raises ValueError with motorka's own message."""
import json
import os
import re
import subprocess
import threading
from pathlib import Path

import numpy
import pytest

import motorka

MOTORKA = os.environ["MOTORKA"]
SOURCE = Path(os.environ["MOTORKA_SOURCE_DIR"])


def cli(*args, cwd=None):
    r = subprocess.run([MOTORKA, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=600)
    assert r.returncode == 0, r.stderr
    return r.stdout


@pytest.fixture(scope="module")
def renderer():
    return motorka.Renderer(validation=True)


def test_a_builtin_frame_is_the_cli_png(renderer, tmp_path):
    frame = renderer.render(motorka.Scene.builtin("luxo"), shading="gouraud", tess=12, size=(160, 120), time=2.5)
    cli("render", "--scene", "luxo", "--shading", "gouraud", "--tess", 12, "--size", "160x120", "--time", 2.5, "--out", tmp_path / "f.png")
    assert isinstance(frame, numpy.ndarray) and frame.shape == (120, 160, 4) and frame.dtype == numpy.uint8
    assert numpy.array_equal(numpy.asarray(frame), motorka.read_image(tmp_path / "f.png"))
    assert frame.stats["triangles"] > 0 and frame.stats["draws"] > 0 and frame.stats["validation_messages"] == 0
    assert frame.stats["gpu_ms"] is None or frame.stats["gpu_ms"] > 0


def test_a_file_and_its_dict_are_the_cli_png(renderer, tmp_path):
    orrery = SOURCE / "scenes" / "orrery.json"
    cli("render", "--scene", orrery, "--size", "200x150", "--time", 1.25, "--shadows", "planar", "--out", tmp_path / "o.png")
    expected = motorka.read_image(tmp_path / "o.png")
    from_file = renderer.render(motorka.Scene.load(orrery), size=(200, 150), time=1.25, shadows="planar")
    as_dict = motorka.Scene.from_dict(json.loads(orrery.read_text()), folder=orrery.parent)
    from_dict = renderer.render(as_dict, size=(200, 150), time=1.25, shadows="planar")
    assert numpy.array_equal(numpy.asarray(from_file), expected)
    assert numpy.array_equal(numpy.asarray(from_dict), expected)
    round_trip = motorka.Scene.from_dict(motorka.Scene.load(orrery).to_dict(), folder=orrery.parent)
    assert numpy.array_equal(numpy.asarray(renderer.render(round_trip, size=(200, 150), time=1.25, shadows="planar")), expected)


def test_a_budget_frame_is_the_cli_png_with_fixed_costs(renderer, tmp_path):
    scene = SOURCE / "examples" / "frame_tests" / "scenes" / "shelf.json"
    cli("render", "--scene", scene, "--size", "160x120", "--max-flip", 0.01, "--plan-costs", "fixed", "--out", tmp_path / "b.png")
    frame = renderer.render(motorka.Scene.load(scene), size=(160, 120), max_flip=0.01, plan_costs="fixed")
    assert numpy.array_equal(numpy.asarray(frame), motorka.read_image(tmp_path / "b.png"))
    assert frame.stats["drawn_with"].startswith("--max-flip 0.01: mean FLIP")


def test_flip_and_error_map_are_compares(renderer, tmp_path):
    luxo = motorka.Scene.builtin("luxo")
    a = renderer.render(luxo, tess=32, size=(160, 120), time=2.5)
    b = renderer.render(luxo, tess=8, size=(160, 120), time=2.5)
    motorka.write_image(tmp_path / "a.png", a)
    motorka.write_image(tmp_path / "b.png", b)
    figures = json.loads(cli("compare", tmp_path / "a.png", tmp_path / "b.png", "--json", "--map", tmp_path / "m.png").splitlines()[0])
    mean, flip_map = motorka.flip(a, b)
    assert mean == figures["mean"] and mean > 0
    assert flip_map.shape == (120, 160) and flip_map.dtype == numpy.float32
    assert float(flip_map.max()) == pytest.approx(figures["max"], abs=1e-7)
    assert numpy.array_equal(numpy.asarray(motorka.error_map(flip_map)), motorka.read_image(tmp_path / "m.png"))
    assert numpy.array_equal(numpy.asarray(motorka.error_map(a, b)), motorka.read_image(tmp_path / "m.png"))
    assert motorka.flip(a, a)[0] == 0.0


def test_reference_gives_the_error_maps_mean(renderer, tmp_path):
    luxo = motorka.Scene.builtin("luxo")
    out = cli("render", "--shading", "phong", "--tess", 16, "--size", "160x120", "--time", 2.5, "--error-map", tmp_path / "e.png",
              "--out", tmp_path / "f.png")
    printed = float(re.search(r"mean FLIP ([0-9.]+)", out).group(1))
    exact = motorka.reference(luxo, size=(160, 120), time=2.5)
    frame = renderer.render(luxo, shading="phong", tess=16, size=(160, 120), time=2.5)
    assert exact.shape == (120, 160, 4)
    assert f"{motorka.flip(exact, frame)[0]:.5f}" == f"{printed:.5f}"


def test_from_dict_errors_carry_the_key_path():
    with pytest.raises(ValueError, match=r"objects\[1\]\.material: .*'nope'"):
        motorka.Scene.from_dict({"objects": [{"geometry": {"surface": "sphere"}},
                                             {"geometry": {"surface": "sphere"}, "material": "nope"}]})
    with pytest.raises(ValueError, match=r"objects\[0\]\.geometry\.n"):
        motorka.Scene.from_dict({"objects": [{"geometry": {"surface": "sphere", "n": -4}}]})
    with pytest.raises(ValueError, match="a scene is a dict of JSON values"):
        motorka.Scene.from_dict({"objects": [{"name": object()}]})


def test_hostile_dicts_end_in_one_line_quickly(renderer, tmp_path, monkeypatch):
    """A dict from strangers: nested deep (past the JSON bound, and past Python's own), claiming a
    huge mesh from a few keys, naming a file outside its folder. Each is a ValueError of one line
    within seconds, before anything is tessellated."""
    import time

    def nested(levels):
        d = {"objects": []}
        for _ in range(levels):
            d = {"objects": [], "camera": d}
        return d

    (tmp_path / "inside").mkdir()
    monkeypatch.chdir(tmp_path / "inside")  # the working directory is a folder files may name too
    motorka.write_image(tmp_path / "outside.png", numpy.zeros((4, 4, 4), numpy.uint8))
    cases = [
        (lambda: motorka.Scene.from_dict(nested(200)), r"nested deeper than 128 levels"),
        (lambda: motorka.Scene.from_dict(nested(100_000)), r"a scene is a dict of JSON values"),
        (lambda: renderer.render(motorka.Scene.from_dict({"objects": [
            {"geometry": {"surface": "sphere", "n": 4096, "m": 4096}, "transform": {"translation": [i, 0, 0]}} for i in range(50)]}),
            size=(64, 48)), r"over --max-triangles 64,000,000"),
        (lambda: motorka.Scene.from_dict({"objects": [{"geometry": {"surface": "sphere"}, "texture": {"image": "../outside.png"}}]},
                                         folder=tmp_path / "inside"), r"'\.\./outside\.png' is outside the folders motorka may read"),
    ]
    for make, message in cases:
        start = time.monotonic()
        with pytest.raises(ValueError, match=message) as raised:
            make()
        assert "\n" not in str(raised.value)
        assert time.monotonic() - start < 5, message


def test_bad_arguments_raise_value_error_with_motorkas_message(renderer):
    luxo = motorka.Scene.builtin("luxo")
    with pytest.raises(ValueError, match=r"--tess: Value 0 not in range 1 to 4096"):
        renderer.render(luxo, tess=0)
    with pytest.raises(ValueError, match=r"--shading: phongg not in \{gouraud,phong,npr,pbr\}"):
        renderer.render(luxo, shading="phongg")
    with pytest.raises(ValueError, match=r"--tesselation"):
        renderer.render(luxo, tesselation=8)
    with pytest.raises(ValueError, match=r"size"):
        renderer.render(luxo, size=(0, 10))
    with pytest.raises(ValueError, match=r"--(tess|max-flip) excludes --(max-flip|tess)"):
        renderer.render(luxo, tess=8, max_flip=0.01)
    with pytest.raises(ValueError, match=r"--frames is not an option of one frame"):
        renderer.render(luxo, frames="0:3")
    with pytest.raises(ValueError, match=r"'lux' is not a built-in scene"):
        motorka.Scene.builtin("lux")
    with pytest.raises(ValueError, match=r"unknown scene|no such file"):
        motorka.Scene.load("nowhere.json")
    bad_gltf = Path(os.environ.get("TMPDIR", "/tmp")) / f"motorka_bad_{os.getpid()}.gltf"
    bad_gltf.write_text('{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 7}}]}], "nodes": [{"mesh": 0}]}')
    try:
        with pytest.raises(ValueError, match=re.escape(bad_gltf.name)):
            renderer.render(motorka.Scene.load(bad_gltf), size=(32, 24))
    finally:
        bad_gltf.unlink()
    with pytest.raises(ValueError, match=r"not an image"):
        motorka.flip(numpy.zeros((4, 4), numpy.uint8), numpy.zeros((4, 4), numpy.uint8))
    with pytest.raises(ValueError, match=r"sizes differ|size"):
        motorka.flip(numpy.zeros((4, 4, 4), numpy.uint8), numpy.zeros((4, 5, 4), numpy.uint8))


def test_frames_share_no_memory_and_show_as_png(renderer):
    luxo = motorka.Scene.builtin("slice")
    a = renderer.render(luxo, size=(64, 48))
    keep = numpy.array(a)
    a[:] = 0
    b = renderer.render(luxo, size=(64, 48))
    assert numpy.array_equal(numpy.asarray(b), keep)
    assert b._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b[:, :, 0]._repr_png_() is None  # a slice is an array like any other


def test_the_gil_is_released_while_a_frame_renders(renderer):
    luxo = motorka.Scene.builtin("luxo")
    thread = threading.Thread(target=lambda: renderer.render(luxo, tess=128, size=(640, 480), time=2.5))
    thread.start()
    spins = 0
    while thread.is_alive():
        spins += 1
    thread.join()
    assert spins > 1000  # with the GIL held for the frame, this thread could not have run


def test_bench_rows_are_the_clis(tmp_path):
    options = dict(scenes=["sphere"], modes=["gouraud", "phong"], tess=[8, 16], sizes=[(160, 120)], quick=True,
                   no_engine_costs=True, no_adaptive=True)
    rows = motorka.bench(as_frame=False, **options)
    cli("bench", "--scenes", "sphere", "--modes", "gouraud,phong", "--tessellations", "8,16", "--sizes", "160x120", "--quick",
        "--no-engine-costs", "--no-adaptive", "--out", tmp_path / "b")
    expected = json.loads((tmp_path / "b" / "results.json").read_text())
    assert len(rows) == len(expected) == 4
    for got, want in zip(rows, expected):
        assert got.keys() == want.keys()
        for key in ("scene", "shading", "n", "size", "triangles", "flip", "psnr_db", "mae", "device", "driver"):
            assert got[key] == want[key], key
    frame = motorka.bench(**options)
    assert list(frame["triangles"]) == [r["triangles"] for r in expected]


def test_no_validation_message_in_any_frame(renderer):
    renderer.render(motorka.Scene.builtin("gallery"), shading="npr", size=(96, 72))
    assert renderer._renderer.validation_messages == 0
