"""The remeshing, the part segmentation and its scores through Python give what the CLI gives."""

import json

import numpy as np
import pytest
import reliefseg

from conftest import DATA, cli, read_labels


@pytest.fixture(scope="module")
def model():
    return DATA / "psb-dev" / "off" / "1.off"


def test_partition_gives_the_clis_parts(model, tmp_path):
    cli("partition", model, "-k", 4, "-o", tmp_path)
    p = reliefseg.partition(reliefseg.read_mesh(model), k=4)
    np.testing.assert_array_equal(p.labels, read_labels(tmp_path / "faces.seg"))
    assert p.parts == len(np.unique(p.labels)) == 4


def test_remesh_gives_the_clis_levels(model, tmp_path):
    cli("remesh", model, "--faces", 2000, "--levels", 1, "-o", tmp_path)
    levels = reliefseg.remesh(reliefseg.read_mesh(model), faces=2000, levels=1)
    assert len(levels) == 2
    for k, level in enumerate(levels):
        written = reliefseg.read_mesh(tmp_path / f"level{k}.ply")
        assert level.mesh.n_faces == written.n_faces
        np.testing.assert_allclose(level.mesh.vertices, written.vertices, rtol=1e-6)
        np.testing.assert_array_equal(level.to_input,
                                      read_labels(tmp_path / f"level{k}_to_input.txt"))
    np.testing.assert_array_equal(levels[1].parents,
                                  read_labels(tmp_path / "level1_parents.txt"))


def test_score_parts_is_the_clis(model, tmp_path):
    truths = sorted((DATA / "psb-dev" / "seg" / "1").glob("1_*.seg"))
    assert truths
    mesh = reliefseg.read_mesh(model)
    labels = reliefseg.partition(mesh, k=4).labels
    (tmp_path / "p.seg").write_text("".join(f"{x}\n" for x in labels))
    expected = json.loads(cli("score-parts", model, "--labels", tmp_path / "p.seg", "--truth",
                              *truths, "--json").stdout)
    got = reliefseg.score_parts(mesh, labels, [read_labels(t) for t in truths])
    for key, value in expected["average"].items():
        assert got["average"][key] == pytest.approx(value, abs=1e-9), key
    with pytest.raises(ValueError, match="one label per face"):
        reliefseg.score_parts(mesh, labels[:-1], [labels])
