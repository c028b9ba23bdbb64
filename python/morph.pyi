"""Type stub of the morph extension module (python/src/*.cpp; docs/python.md)."""
import os
from typing import Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

# (V, 3) positions: float32 (float64 is rounded to float32), any strides.
_Positions = npt.ArrayLike
# (T, 3) vertex indices of any integer dtype, each in [0, 2^32 - 1].
_Triangles = npt.ArrayLike
# 3, 9 or 12 candidate planes; one normal (x, y, z); or a (K, 3) array of normals.
_Planes = Union[int, Sequence[float], npt.ArrayLike]
_Path = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]

def methods() -> list[str]:
    """The method names: linear, paper, uniform, axis, midpoint, keyed, arap."""

def read_mesh(path: _Path) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32]]:
    """An .obj or .ply file as ((V, 3) float32, (T, 3) uint32). OSError when it
    cannot be opened, ValueError for anything else."""

class Morph:
    """One morph of one mesh pair by one method (see help(morph.Morph))."""

    def __init__(
        self,
        v_from: _Positions,
        v_to: _Positions,
        triangles: _Triangles,
        method: str = "keyed",
        planes: _Planes = 12,
        normals: str = "paper",
        scope: str = "mesh",
        threads: int = 0,
        segments: int = 12,
        device: str = "cpu",
        validation: bool = False,
    ) -> None: ...
    def frame(self, t: float, out: npt.NDArray[np.float32] | None = None) -> npt.NDArray[np.float32]:
        """The (V, 3) float32 shape at t (rounded to float32), new or in `out`,
        on m.device ("gpu": within gpu_tolerance(t) of the CPU's)."""
    def frames(self, ts: Sequence[float] | npt.ArrayLike) -> npt.NDArray[np.float32]:
        """The (N, V, 3) float32 shapes at every t of ts."""
    def quality(
        self, frames: int = 41, reference: _Positions | None = None, path: bool = True
    ) -> dict[str, object]:
        """Volume, area, edge-length, collapse measures and the distance to the
        ARAP path (path=True) over t = k/(frames - 1)."""
    def gpu_tolerance(self, t: float) -> npt.NDArray[np.float64]:
        """Per vertex, the largest |GPU - CPU| of frame(t) (morph/vk/tolerance.h)."""
    @property
    def device(self) -> str:
        """Where frames are evaluated: "gpu" or "cpu" (device="auto" chose or fell back)."""
    @property
    def device_info(self) -> str:
        """As report.json's "device": "gpu: NAME (DRIVER)", "cpu", "cpu (device auto: WHY)"."""
    @property
    def validation_messages(self) -> int:
        """Vulkan validation messages so far (validation=True); 0 on the CPU."""
    @property
    def method(self) -> str:
        """The method's name."""
    @property
    def vertex_count(self) -> int:
        """V, the number of vertices."""
    @property
    def report(self) -> dict[str, object]:
        """The preprocessing's report, with report.json's field names."""

class Rig:
    """A neutral mesh and named targets, blended per frame by weights."""

    def __init__(
        self,
        neutral: _Positions,
        targets: Mapping[str, _Positions],
        triangles: _Triangles,
        method: str = "keyed",
        planes: _Planes = 12,
        normals: str = "paper",
        threads: int = 0,
        segments: int = 2,
        device: str = "cpu",
        validation: bool = False,
    ) -> None: ...
    def frame(
        self,
        weights: Mapping[str, float] | Sequence[float] | npt.ArrayLike,
        out: npt.NDArray[np.float32] | None = None,
    ) -> npt.NDArray[np.float32]:
        """The (V, 3) float32 shape for the weights (by name or in target order)."""
    def gpu_tolerance(
        self, weights: Mapping[str, float] | Sequence[float] | npt.ArrayLike
    ) -> npt.NDArray[np.float64]:
        """Per vertex, the largest |GPU - CPU| of frame(weights) (morph/vk/rig_tolerance.h)."""
    @property
    def device(self) -> str:
        """Where frames are evaluated: "gpu" or "cpu"."""
    @property
    def device_info(self) -> str:
        """"gpu: NAME (DRIVER)", "cpu" or "cpu (device auto: WHY)"."""
    @property
    def validation_messages(self) -> int:
        """Vulkan validation messages so far (validation=True); 0 on the CPU."""
    @property
    def targets(self) -> list[str]:
        """The target names, in order."""
    @property
    def planes(self) -> dict[str, str]:
        """The plane each target's plan chose."""
    @property
    def method(self) -> str:
        """The method's name."""
    @property
    def vertex_count(self) -> int:
        """V, the number of vertices."""
    @property
    def segments(self) -> int:
        """Records per entry: K for keyed, else 1."""
    @property
    def entry_count(self) -> int:
        """The (target, vertex) pairs the rig stores."""
