"""The Mesh, its arrays and files, the scenes and the scores: reliefseg/core, synth and eval
through Python."""

import json
import pathlib

import numpy as np
import pytest
import reliefseg

from conftest import DATA, cli, read_labels


def square():
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    return v, f


def test_arrays_round_trip_and_views_share_the_mesh_memory():
    v, f = square()
    mesh = reliefseg.Mesh.from_arrays(v, f)
    assert mesh.n_vertices == 4 and mesh.n_faces == 2
    np.testing.assert_array_equal(mesh.vertices, v)
    np.testing.assert_array_equal(mesh.faces, f)
    # Views, not copies: every access returns the same memory, which the mesh owns.
    a, b = mesh.vertices, mesh.vertices
    assert a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    assert mesh.faces.__array_interface__["data"][0] == mesh.faces.__array_interface__["data"][0]
    assert not a.flags.owndata and not a.flags.writeable
    assert a.base is mesh or a.base.base is mesh


def test_a_view_keeps_its_mesh_alive():
    v, f = square()
    vertices = reliefseg.Mesh.from_arrays(v, f).vertices  # the mesh has no other reference
    import gc

    gc.collect()
    np.testing.assert_array_equal(vertices, v)


def test_a_mesh_and_a_result_holding_meshes_pickle():
    import pickle

    scene = reliefseg.synth("bird-dimples", vertices=5000)
    copy = pickle.loads(pickle.dumps(scene.mesh))
    np.testing.assert_array_equal(copy.vertices, scene.mesh.vertices)
    np.testing.assert_array_equal(copy.faces, scene.mesh.faces)
    again = pickle.loads(pickle.dumps(scene))  # a dataclass holding a Mesh, as Dask sends it
    assert again.mesh.n_faces == scene.mesh.n_faces and again.name == scene.name


def test_arrays_of_other_types_and_orders_are_converted():
    v, f = square()
    mesh = reliefseg.Mesh.from_arrays(np.asfortranarray(v.astype(np.float32)), f.astype(np.uint8))
    np.testing.assert_array_equal(mesh.vertices, v)
    np.testing.assert_array_equal(mesh.faces, f)


@pytest.mark.parametrize("vertices, faces, message", [
    (np.zeros((4, 2)), [[0, 1, 2]], "vertices: expected an (n, 3) array"),
    (np.zeros((4, 3)), [[0, 1]], "faces: expected an (m, 3) array"),
    (np.eye(3), [[0, 1, 3]], "faces: face 0 has vertex 3, outside 0..2"),
    (np.eye(3), [[0, -1, 2]], "faces: face 0 has vertex -1, outside 0..2"),
    ([[0, 0, 0], [1, 0, np.nan], [0, 1, 0]], [[0, 1, 2]], "NaN"),
])
def test_bad_arrays_are_value_errors(vertices, faces, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        reliefseg.Mesh.from_arrays(np.asarray(vertices, dtype=float), np.asarray(faces))


def test_info_is_the_clis_and_files_round_trip(tmp_path):
    path = DATA / "psb-dev" / "off" / "1.off"
    mesh = reliefseg.read_mesh(path)
    expected = json.loads(cli("info", "--json", path).stdout)
    del expected["file"]
    assert mesh.info() == expected
    for ext in ("off", "obj", "ply"):
        out = tmp_path / f"copy.{ext}"
        mesh.write(out)
        again = reliefseg.read_mesh(out)
        assert again.n_faces == mesh.n_faces
        np.testing.assert_allclose(np.sort(again.vertices, axis=0), np.sort(mesh.vertices, axis=0),
                                   rtol=1e-6)


def test_reader_errors_keep_the_librarys_message(tmp_path):
    with pytest.raises(FileNotFoundError):
        reliefseg.read_mesh(tmp_path / "missing.off")
    bad = pathlib.Path(__file__).parents[1] / "data" / "malformed" / "bad_header.off"
    expected = cli("info", bad, check=False)
    assert expected.returncode == 3
    with pytest.raises(ValueError) as error:
        reliefseg.read_mesh(bad)
    assert str(error.value) in expected.stderr
    with pytest.raises(OSError):
        reliefseg.Mesh.from_arrays(*square()).write(tmp_path / "no" / "such" / "folder.ply")


def test_synth_gives_the_clis_scene(scene, scene_json):
    s = reliefseg.synth("bird-dimples", vertices=20000)
    written = reliefseg.read_mesh(scene / "mesh.ply")
    assert s.mesh.n_vertices == written.n_vertices == scene_json["vertices"]
    np.testing.assert_allclose(s.mesh.vertices, written.vertices, atol=1e-6)
    np.testing.assert_array_equal(s.labels, read_labels(scene / "gt_labels.txt"))
    assert s.relief_height == pytest.approx(scene_json["relief_height"])
    assert len(s.contours) == len(json.loads((scene / "contour.json").read_text())["contours"])
    random = reliefseg.synth("random", seed=3, vertices=5000)
    assert random.name == "random-3" and random.mesh.n_vertices > 4000
    with pytest.raises(ValueError):
        reliefseg.synth("no-such-scene")


def test_score_is_the_clis(scene):
    truth = read_labels(scene / "gt_labels.txt")
    labels = truth.copy()
    labels[:500] = 1 - labels[:500]
    (scene / "noisy.txt").write_text("".join(f"{x}\n" for x in labels))
    expected = json.loads(cli("score", "--truth", scene / "gt_labels.txt", "--labels",
                              scene / "noisy.txt", "--json").stdout)
    got = reliefseg.score(truth, labels)
    assert got["kappa"] == pytest.approx(expected["kappa"], abs=1e-12)
    assert got["confusion"] == expected["confusion"]
    perfect = reliefseg.score(truth, truth, mesh=reliefseg.read_mesh(scene / "mesh.ply"),
                              truth_boundary=scene / "gt_boundary.json",
                              boundary=scene / "gt_boundary.json")
    assert perfect["kappa"] == 1.0
    assert perfect["boundary_distance"]["predicted_to_truth"]["mean"] == pytest.approx(0, abs=1e-9)
    with pytest.raises(ValueError, match="labels: 3 values"):
        reliefseg.score(truth, [0, 1, 0])
