"""Typed stubs of reliefseg's Python module (docs/python.md)."""

import os
from typing import Any, Callable, Literal, Sequence, TypedDict

import numpy as np
import numpy.typing as npt

PathLike = str | os.PathLike[str]
Progress = Callable[[str], None] | None

class Curve(TypedDict):
    closed: bool
    points: npt.NDArray[np.float64]  # (n, 3)

Spots = PathLike | dict[str, Any]
Curves = PathLike | dict[str, Any] | Sequence[npt.ArrayLike | dict[str, Any]]

class Scene:
    name: str
    mesh: Mesh
    labels: npt.NDArray[np.uint8]
    boundary: list[Curve]
    contours: list[Curve]
    spots: dict[str, Any]
    relief_height: float
    texture_period: float
    mean_edge_length: float

class Features:
    values: npt.NDArray[np.float64]
    features: list[str]
    vertices: npt.NDArray[np.uint32]
    radius: float

class Classification:
    labels: npt.NDArray[np.int32]
    decision_values: npt.NDArray[np.float64]
    features: list[str]
    radius: float
    texture_period: float
    training_kappa: float
    cv_kappa: float
    outliers: npt.NDArray[np.uint32]
    problems: list[str]
    report: dict[str, Any]

class Extraction:
    labels: npt.NDArray[np.int32] | None
    boundary: list[Curve]
    relief: Mesh | None
    background: Mesh | None
    method: str | None
    failure: str | None
    failure_reason: str | None
    problems: list[str]
    relief_height: float
    against_normals: bool
    report: dict[str, Any]

class Level:
    mesh: Mesh
    to_input: npt.NDArray[np.uint32]
    input_to_level: npt.NDArray[np.uint32]
    parents: npt.NDArray[np.uint32]

class Partition:
    labels: npt.NDArray[np.int32]
    parts: int
    fs_level_faces: list[int]
    seconds: float

class ReliefBase:
    relief: Mesh
    base: Mesh
    filled: Mesh
    height: npt.NDArray[np.float64]
    height_map: npt.NDArray[np.float32]
    pixel: float
    distortion: dict[str, float]
    texture_period: float
    period_measured: bool
    cutoff: float
    problems: list[str]

class Transfer:
    mesh: Mesh
    labels: npt.NDArray[np.int32]
    height: npt.NDArray[np.float64]
    map_point: npt.NDArray[np.float64]
    anchor: list[float]
    normal: list[float]
    added_vertices: int
    distortion: dict[str, float]

class Mesh:
    @staticmethod
    def from_arrays(
        vertices: npt.ArrayLike,
        faces: npt.ArrayLike,
        non_manifold: Literal["split", "refuse"] = "split",
    ) -> Mesh: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...  # (n, 3), read-only view
    @property
    def faces(self) -> npt.NDArray[np.int32]: ...  # (m, 3), read-only view
    @property
    def n_vertices(self) -> int: ...
    @property
    def n_faces(self) -> int: ...
    def info(self) -> dict[str, Any]: ...
    def write(self, path: PathLike) -> None: ...

def read_mesh(
    path: PathLike, non_manifold: Literal["split", "refuse"] = "split", weld: bool = False
) -> Mesh: ...
def synth(name: str, vertices: int = 0, seed: int = 1, noise: float = 0.02) -> Scene: ...
def score(
    truth: npt.ArrayLike,
    labels: npt.ArrayLike,
    *,
    mesh: Mesh | None = None,
    truth_boundary: Curves | None = None,
    boundary: Curves | None = None,
) -> dict[str, Any]: ...
def texture_features(
    mesh: Mesh,
    *,
    radius: float = 0.0,
    features: str | Sequence[str] | None = None,
    vertices: Sequence[int] | npt.ArrayLike | None = None,
    balls: Literal["geodesic", "euclidean"] = "geodesic",
) -> Features: ...
def classify(
    mesh: Mesh,
    spots: Spots,
    *,
    select: Literal["sffs", "all", "kappa"] = "sffs",
    svm_search: bool = False,
    regions: Literal["marked", "all"] = "marked",
    region_gap: float = 0.5,
    radius: float = 0.0,
    balls: Literal["geodesic", "euclidean"] = "geodesic",
    seed: int = 1,
    folds: int = 3,
    search_samples: int = 1500,
    training_samples: int = 10000,
    progress: Progress = None,
    proxy: bool = True,
) -> Classification: ...
def extract(
    mesh: Mesh,
    contours: Curves,
    *,
    spots: Spots | None = None,
    method: Literal["auto", "smooth", "classify"] = "auto",
    relief_height: float = 0.0,
    max_foot_shift: float = 1.0,
    wall_reach: float = 4.0,
    smooth_iterations: int = 0,
    smoothing: Literal["laplacian", "taubin"] = "laplacian",
    progress: Progress = None,
    proxy: bool = True,
    **classify_options: Any,
) -> Extraction: ...
def remesh(
    mesh: Mesh, *, faces: int = 10000, levels: int = 0, sensitivity: float = 0.05
) -> list[Level]: ...
def partition(
    mesh: Mesh,
    *,
    k: int = 0,
    levels: int = 1,
    weights: tuple[float, float] | None = None,
    seed: int = 1,
    progress: Progress = None,
) -> Partition: ...
def relief_base(
    mesh: Mesh,
    labels: npt.ArrayLike,
    *,
    texture_period: float = 0.0,
    cutoff_periods: float = 4.0,
    margin_periods: float = 0.25,
    pixel: float = 0.0,
) -> ReliefBase: ...
def transfer(
    height_map: npt.ArrayLike,
    pixel: float,
    target: Mesh,
    at: Sequence[float],
    *,
    direction: Sequence[float] | None = None,
    rotate: float = 0.0,
    scale: float = 1.0,
    height_scale: float = 1.0,
    blend: float = 0.0,
    sharp_angle: float = 40.0,
) -> Transfer: ...
def score_parts(
    mesh: Mesh, labels: npt.ArrayLike, truths: Sequence[npt.ArrayLike]
) -> dict[str, Any]: ...
