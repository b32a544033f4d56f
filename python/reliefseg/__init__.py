"""reliefseg: relief segmentation (paper 000) and feature-sensitive part segmentation
(paper 001) of triangle meshes, on numpy arrays. See docs/python.md.

Every job takes a Mesh and keyword options named as the CLI's (``--relief-height`` is
``relief_height``) and returns a frozen dataclass of numpy arrays and plain values; the scores
are dicts, as the CLI's ``--json`` prints them. The library's bad-input errors are ValueError
with its message, I/O errors OSError; the C++ runs without the GIL.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from typing import Any

import numpy as np

from . import _reliefseg
from ._reliefseg import Mesh, read_mesh, score, score_parts

__all__ = [
    "Classification",
    "Extraction",
    "Features",
    "Level",
    "Mesh",
    "Partition",
    "ReliefBase",
    "Scene",
    "Transfer",
    "classify",
    "extract",
    "partition",
    "read_mesh",
    "relief_base",
    "remesh",
    "score",
    "score_parts",
    "synth",
    "texture_features",
    "transfer",
]


@dataclasses.dataclass(frozen=True)
class Scene:
    """A synthetic scene with its truth (`reliefseg synth`)."""

    name: str
    mesh: Mesh
    labels: np.ndarray  # uint8 per vertex, 1 = relief
    boundary: list[dict[str, Any]]  # the true boundary: {"closed", "points"} curves
    contours: list[dict[str, Any]]  # the rough contours a user would draw
    spots: dict[str, Any]  # the training spots, in spots.json's layout
    relief_height: float
    texture_period: float
    mean_edge_length: float


@dataclasses.dataclass(frozen=True)
class Features:
    """Texture features (`reliefseg features`)."""

    values: np.ndarray  # float64, rows by features, Fortran order (the library's matrix)
    features: list[str]  # the columns' names, F_ij
    vertices: np.ndarray  # the rows' vertex ids
    radius: float  # the r used


@dataclasses.dataclass(frozen=True)
class Classification:
    """Relief or background per vertex (`reliefseg classify`)."""

    labels: np.ndarray  # int per vertex, 1 = relief
    decision_values: np.ndarray  # the SVM's, positive for relief
    features: list[str]  # the selected features
    radius: float
    texture_period: float  # estimated on the background spots; 0 when none
    training_kappa: float
    cv_kappa: float
    outliers: np.ndarray  # training vertices the SVM puts in the other class
    problems: list[str]  # what the classification's own figures say against it
    report: dict[str, Any]  # as classification.json
    proxy: Mesh | None  # the remeshed scan it ran on, when it ran on one (report["proxy"])


@dataclasses.dataclass(frozen=True)
class Extraction:
    """The relief cut out of the scan (`reliefseg extract`). When the result failed its own
    checks (the CLI's exit 4), `failure` says why and labels, relief, background are None."""

    labels: np.ndarray | None  # int per vertex, 1 = relief
    boundary: list[dict[str, Any]]  # the final contours
    relief: Mesh | None
    background: Mesh | None
    method: str | None  # the approach that gave the result
    failure: str | None
    failure_reason: str | None
    problems: list[str]  # warnings of a result
    relief_height: float
    against_normals: bool  # the relief stands against the faces' normals
    report: dict[str, Any]  # as report.json
    proxy: Mesh | None  # the remeshed scan it ran on, when it ran on one (report["proxy"])


@dataclasses.dataclass(frozen=True)
class ReliefBase:
    """The surface under a segmented relief and the relief's heights (`reliefseg relief-base`)."""

    relief: Mesh  # the faces whose three corners are relief
    base: Mesh  # the same faces at the fitted base
    filled: Mesh  # the input with the fit in place of the relief and the background near it
    height: np.ndarray  # per relief vertex, its height above the base
    height_map: np.ndarray  # float32 (rows, columns), rows top first, NaN outside the relief
    pixel: float  # the height map's, model units
    distortion: dict[str, float]  # of the flattening
    texture_period: float
    period_measured: bool
    cutoff: float
    problems: list[str]  # what the fit cannot vouch for (an uncertain period)


@dataclasses.dataclass(frozen=True)
class Transfer:
    """A height map's relief placed on another surface (`reliefseg transfer`)."""

    mesh: Mesh  # the target, refined under the footprint and displaced
    labels: np.ndarray  # int per vertex, 1 where the relief or its foot's blend moved it
    height: np.ndarray  # per vertex, how far it moved along the target's normal
    map_point: np.ndarray  # (n, 2) the map point (pixels) each vertex sampled; NaN beyond
    anchor: list[float]
    normal: list[float]
    added_vertices: int
    distortion: dict[str, float]


@dataclasses.dataclass(frozen=True)
class Level:
    """A level of the feature-sensitive remeshing (`reliefseg remesh`)."""

    mesh: Mesh
    to_input: np.ndarray  # per face, the input face it lies on
    input_to_level: np.ndarray  # per input face, its face on this level
    parents: np.ndarray  # per face, its face on the level before (empty on the coarsest)


@dataclasses.dataclass(frozen=True)
class Partition:
    """Parts per face (`reliefseg partition`)."""

    labels: np.ndarray  # part per face
    parts: int
    fs_level_faces: list[int]
    seconds: float


def _returning(result_type, many=False):
    """The binding `function` returning `result_type` (a list of them with `many`) built from
    the dicts it returns, with its docstring."""

    def wrap(function):
        @functools.wraps(function)
        def call(*args, **kwargs):
            result = function(*args, **kwargs)
            return [result_type(**r) for r in result] if many else result_type(**result)

        returned = f"list[reliefseg.{result_type.__name__}]" if many else \
            f"reliefseg.{result_type.__name__}"
        call.__doc__ = re.sub(r" -> \w+", " -> " + returned, function.__doc__, count=1)
        call.__module__ = __name__
        return call

    return wrap


synth = _returning(Scene)(_reliefseg.synth)
texture_features = _returning(Features)(_reliefseg.texture_features)
classify = _returning(Classification)(_reliefseg.classify)
extract = _returning(Extraction)(_reliefseg.extract)
partition = _returning(Partition)(_reliefseg.partition)
relief_base = _returning(ReliefBase)(_reliefseg.relief_base)
transfer = _returning(Transfer)(_reliefseg.transfer)
remesh = _returning(Level, many=True)(_reliefseg.remesh)
