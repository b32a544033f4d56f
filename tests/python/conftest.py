"""Shared fixtures of the Python module's tests: the CLI beside the module, and scenes it
writes (the same files both read)."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

CLI = os.environ.get("RELIEFSEG_CLI", "reliefseg")
DATA = Path(os.environ.get("RELIEFSEG_DATA_DIR", Path(__file__).parents[3] / "shared" / "data"))


def cli(*args, check=True):
    """Runs the CLI quietly; returns the completed process."""
    return subprocess.run([CLI, "-q", *map(str, args)], capture_output=True, text=True,
                          check=check)


def read_labels(path):
    return np.loadtxt(path, dtype=np.int64, ndmin=1)


@pytest.fixture(scope="session")
def scene(tmp_path_factory):
    """bird-dimples at 20k vertices, written by `reliefseg synth`."""
    folder = tmp_path_factory.mktemp("bird")
    cli("synth", "bird-dimples", "--vertices", 20000, "-o", folder)
    return folder


@pytest.fixture(scope="session")
def scene_json(scene):
    return json.loads((scene / "scene.json").read_text())
