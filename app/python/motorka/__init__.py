"""motorka in Python: frames as NumPy arrays, scenes from dicts, the exact reference and FLIP.

    import motorka
    renderer = motorka.Renderer()
    frame = renderer.render(motorka.Scene.builtin("luxo"), shading="gouraud", tess=12, size=(320, 240), time=2.5)
    mean, flip_map = motorka.flip(motorka.reference(motorka.Scene.builtin("luxo"), size=(320, 240), time=2.5), frame)

Every frame is drawn by the code that `motorka render` runs, with render's options by their names
(``max_flip`` is ``--max-flip``): the same options give the same pixels as the command line's PNG.
A bad option or scene raises ValueError with motorka's own one-line message. docs/python.md has
the whole API.
"""
from __future__ import annotations

import json
import os
import shutil
import tempfile
from typing import Any, Optional, Sequence, Tuple, Union

import numpy

from . import _motorka

__version__ = _motorka.__version__
SizeLike = Union[Tuple[int, int], str]  # (width, height) or "WxH"
SceneLike = Union["Scene", dict, str, os.PathLike]  # a Scene, a scene file's dict, or a path

__all__ = ["Scene", "Renderer", "Frame", "reference", "flip", "error_map", "bench", "read_image", "write_image"]


class Frame(numpy.ndarray):
    """An (height, width, 4) uint8 RGBA frame; ``stats`` says what drew it (triangles, draws,
    gpu_ms, drawn_with). It is a NumPy array (its own copy: nothing is shared with motorka) that
    Jupyter shows as a picture."""

    def __new__(cls, array: numpy.ndarray, stats: Optional[dict] = None) -> "Frame":
        frame = numpy.asarray(array).view(cls)
        frame.stats = stats
        return frame

    def __array_finalize__(self, obj):
        self.stats = getattr(obj, "stats", None)

    def _repr_png_(self) -> Optional[bytes]:
        if self.ndim != 3 or self.shape[2] not in (3, 4) or self.dtype != numpy.uint8:
            return None  # a slice of a frame is an array like any other
        return _motorka.encode_png(numpy.ascontiguousarray(self))


class Scene:
    """A scene to draw: a built-in one, a file (scene file, glTF, OBJ) or a scene file's JSON as a
    dict. Read and checked when made; drawing builds it afresh each time (a frame never changes
    the Scene)."""

    def __init__(self, source):
        self._source = source

    @classmethod
    def builtin(cls, name: str) -> "Scene":
        """"luxo" (LuxoGrandpa), "gallery" or "slice"."""
        return cls(_motorka.SceneSource.builtin(name))

    @classmethod
    def load(cls, path: Union[str, os.PathLike]) -> "Scene":
        """A scene file (.json, docs/scenes.md), a glTF (.gltf, .glb) or an OBJ."""
        return cls(_motorka.SceneSource.load(os.fspath(path)))

    @classmethod
    def from_dict(cls, scene: dict, folder: Union[str, os.PathLike, None] = None) -> "Scene":
        """A scene file's JSON as a dict, checked as a file is; relative paths (textures, meshes)
        lie in `folder` (default: the working directory). A ValueError names the key:
        "objects[0].material: no material named 'x'"."""
        try:
            text = json.dumps(scene, indent=1, allow_nan=False)
        except (TypeError, ValueError, RecursionError) as e:  # RecursionError: nested past Python's own depth
            raise ValueError(f"a scene is a dict of JSON values: {e}") from None
        return cls(_motorka.SceneSource.from_text(text, os.fspath(folder) if folder is not None else ""))

    def to_dict(self) -> dict:
        """The scene file's JSON as a dict (LuxoGrandpa and the gallery are scene files too)."""
        return json.loads(self._source.to_text())

    def __repr__(self) -> str:
        return f"motorka.Scene({self._source.describe()})"


def _render_args(options):
    """render's options from keyword arguments: max_flip=0.01 -> ("--max-flip", "0.01")."""
    args = []
    for key, value in options.items():
        if value is None:
            continue
        option = "--" + key.replace("_", "-")
        if value is True:
            args.append((option, ""))
        elif value is False:
            continue
        elif key == "size" and not isinstance(value, str):
            width, height = value
            args.append((option, f"{int(width)}x{int(height)}"))
        elif isinstance(value, float):
            args.append((option, repr(value)))
        else:
            args.append((option, str(value)))
    return args


def _scene(scene):
    if isinstance(scene, Scene):
        return scene._source
    if isinstance(scene, dict):
        return Scene.from_dict(scene)._source
    if isinstance(scene, (str, os.PathLike)):
        return Scene.load(scene)._source
    raise ValueError(f"a scene is a motorka.Scene, a dict or a path, not {type(scene).__name__}")


class Renderer:
    """One Vulkan device for many frames (lavapipe without a GPU). `device`: a device whose name
    contains it (or MOTORKA_DEVICE); `validation`: the Khronos layer on (or MOTORKA_VALIDATION=1),
    its messages counted in each frame's stats. Use one Renderer from one thread at a time."""

    def __init__(self, device: Optional[str] = None, validation: bool = False):
        self._renderer = _motorka.Renderer(device or "", bool(validation))

    @property
    def device_name(self) -> str:
        return self._renderer.device_name

    @property
    def driver(self) -> str:
        return self._renderer.driver

    def render(self, scene: SceneLike, *, shading: Optional[str] = None, tess: Optional[int] = None, size: SizeLike = (600, 600),
               time: float = 0.0, shadows: Optional[str] = None, max_flip: Optional[float] = None, **options: Any) -> Frame:
        """The frame as an (h, w, 4) uint8 Frame, with `stats`. Any of render's options by name:
        lamp_shadow, glass, shadow_density, shadow_map_size, full_casters, depth, animation,
        mesh, texture, plan_costs."""
        args = _render_args(dict(shading=shading, tess=tess, size=size, time=time, shadows=shadows, max_flip=max_flip, **options))
        image, stats = self._renderer.render(_scene(scene), args)
        return Frame(image, stats)


def reference(scene: SceneLike, *, size: SizeLike = (600, 600), time: float = 0.0, **options: Any) -> Frame:
    """The exact frame: the CPU reference, ray cast on the exact geometry (docs/ground-truth.md)."""
    return Frame(_motorka.reference(_scene(scene), _render_args(dict(size=size, time=time, **options))))


def flip(reference: numpy.ndarray, test: numpy.ndarray) -> Tuple[float, numpy.ndarray]:
    """(mean FLIP, per-pixel map as an (h, w) float32 array) of `test` against `reference`."""
    return _motorka.flip(numpy.asarray(reference), numpy.asarray(test))


def error_map(reference_or_map: numpy.ndarray, test: Optional[numpy.ndarray] = None) -> Frame:
    """The magma picture of a FLIP map (black: no difference; pale yellow: the largest), from
    flip()'s map or from two images."""
    flip_map = reference_or_map if test is None else flip(reference_or_map, test)[1]
    return Frame(_motorka.error_map(numpy.asarray(flip_map, dtype=numpy.float32)))


def read_image(path: Union[str, os.PathLike]) -> Frame:
    """A PNG or JPEG as an (h, w, 4) uint8 array."""
    return Frame(_motorka.read_image(os.fspath(path)))


def write_image(path: Union[str, os.PathLike], image: numpy.ndarray) -> None:
    """A PNG, written whole or not at all."""
    _motorka.write_image(os.fspath(path), numpy.asarray(image))


def _bench_args(options):
    args = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        option = "--" + key.replace("_", "-")
        if value is True:
            args.append(option)
            continue
        if key == "sizes":
            value = [v if isinstance(v, str) else f"{int(v[0])}x{int(v[1])}" for v in value]
        if isinstance(value, (list, tuple)):
            value = ",".join(str(v) for v in value)
        args += [option, str(value)]
    return args


def bench(*, scenes: Optional[Sequence[str]] = None, modes: Optional[Sequence[str]] = None, tess: Optional[Sequence[int]] = None,
          sizes: Optional[Sequence[SizeLike]] = None, out: Union[str, os.PathLike, None] = None, as_frame: Optional[bool] = None,
          **options: Any):
    """`motorka bench` with its options by name (frames, rounds, quick, budgets, no_adaptive, ...):
    the rows of its results.json, as a pandas DataFrame where pandas is installed (as_frame=False:
    a list of dicts). `out` keeps the bench's folder (index.html, plots); by default it is removed."""
    folder = os.fspath(out) if out is not None else tempfile.mkdtemp(prefix="motorka_bench_")
    try:
        args = _bench_args(dict(scenes=scenes, modes=modes, tessellations=tess, sizes=sizes, out=folder, **options))
        status = _motorka.bench(args)
        if status != 0:
            raise RuntimeError(f"bench exited {status} (3: the validation layer spoke)")
        with open(os.path.join(folder, "results.json")) as f:
            rows = json.load(f)
    finally:
        if out is None:
            shutil.rmtree(folder, ignore_errors=True)
    if as_frame is False:
        return rows
    try:
        import pandas
    except ImportError:
        if as_frame:
            raise
        return rows
    return pandas.DataFrame(rows)
