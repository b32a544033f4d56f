"""reliefseg: relief segmentation (paper 000) and feature-sensitive part segmentation
(paper 001) of triangle meshes, on numpy arrays. See docs/python.md.

Every job takes a Mesh and keyword options named as the CLI's (``--relief-height`` is
``relief_height``) and returns a dict of numpy arrays and plain values. The library's bad-input
errors are ValueError with its message, I/O errors OSError; the C++ runs without the GIL.
"""

from ._reliefseg import (
    Mesh,
    classify,
    extract,
    partition,
    read_mesh,
    remesh,
    score,
    score_parts,
    synth,
    texture_features,
)

__all__ = [
    "Mesh",
    "classify",
    "extract",
    "partition",
    "read_mesh",
    "remesh",
    "score",
    "score_parts",
    "synth",
    "texture_features",
]
