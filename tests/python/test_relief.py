"""The texture features, the classification and the extraction through Python give what the
CLI gives on the same files; bad input is a ValueError with the library's words; the C++ runs
without the GIL."""

import threading

import numpy as np
import pytest
import reliefseg

from conftest import cli, read_labels


@pytest.fixture(scope="module")
def mesh(scene):
    return reliefseg.read_mesh(scene / "mesh.ply")


@pytest.mark.parametrize("method", ["smooth", "classify", "auto"])
def test_extract_gives_the_clis_labels(scene, mesh, tmp_path, method):
    out = tmp_path / method
    run = cli("extract", scene / "mesh.ply", "--contour", scene / "contour.json", "--spots",
              scene / "spots.json", "--method", method, "-o", out, check=False)
    x = reliefseg.extract(mesh, scene / "contour.json", spots=scene / "spots.json", method=method)
    if run.returncode == 4:
        assert x.failure is not None and x.labels is None
        assert x.failure in run.stderr
        return
    assert run.returncode == 0, run.stderr
    assert x.failure is None
    np.testing.assert_array_equal(x.labels, read_labels(out / "labels.txt"))
    relief = reliefseg.read_mesh(out / "relief.ply")
    assert x.relief.n_faces == relief.n_faces
    assert x.report["method"] == x.method


def test_spots_and_contours_as_python_values(scene, mesh):
    s = reliefseg.synth("bird-dimples", vertices=20000)
    from_files = reliefseg.extract(mesh, scene / "contour.json", method="smooth")
    as_arrays = reliefseg.extract(mesh, [c["points"] for c in s.contours], method="smooth")
    np.testing.assert_array_equal(from_files.labels, as_arrays.labels)
    c = reliefseg.classify(mesh, s.spots)
    expected = reliefseg.classify(mesh, scene / "spots.json")
    np.testing.assert_array_equal(c.labels, expected.labels)


def test_classify_gives_the_clis_labels_and_decision_values(scene, mesh, tmp_path):
    cli("classify", scene / "mesh.ply", "--spots", scene / "spots.json", "-o", tmp_path)
    c = reliefseg.classify(mesh, scene / "spots.json")
    np.testing.assert_array_equal(c.labels, read_labels(tmp_path / "classification.txt"))
    decision = np.load(tmp_path / "decision_values.npy")
    np.testing.assert_allclose(c.decision_values, decision.ravel(), rtol=1e-6)  # float32
    assert c.features == [f["name"] for f in c.report["features"]]
    assert c.labels.flags.owndata is False  # the library's vector, not a copy
    assert c.report["proxy"]["used"] is False  # the scene is no finer than its texture needs
    assert c.proxy is None
    off = reliefseg.classify(mesh, scene / "spots.json", proxy=False)
    assert off.report["proxy"]["reason"] == "no proxy asked for"


def test_a_scan_finer_than_its_texture_needs_is_classified_on_a_proxy_it_returns():
    fine = reliefseg.synth("bird-dimples", vertices=300000)  # 18 edges a measured period
    c = reliefseg.classify(fine.mesh, fine.spots)
    assert c.report["proxy"]["used"] is True
    assert c.proxy.n_vertices == c.report["proxy"]["vertices"] < fine.mesh.n_vertices / 2
    assert c.labels.shape == (fine.mesh.n_vertices,)  # carried back onto the scan


def test_texture_features_give_the_clis_matrix(scene, mesh, tmp_path):
    cli("features", scene / "mesh.ply", "--features", "F_69,F_13", "-o", tmp_path / "f.npy")
    f = reliefseg.texture_features(mesh, features=["F_69", "F_13"])
    np.testing.assert_allclose(f.values, np.load(tmp_path / "f.npy"), rtol=1e-6)  # float32
    assert f.features == ["F_69", "F_13"] and f.values.shape == (mesh.n_vertices, 2)
    assert f.values.flags.f_contiguous and not f.values.flags.owndata  # the library's matrix
    at = reliefseg.texture_features(mesh, features="all", vertices=[5, 7])
    assert at.values.shape == (2, 81)
    column = at.features.index("F_69")
    np.testing.assert_allclose(at.values[:, column], f.values[[5, 7], 0], rtol=1e-12)


def test_bad_input_is_a_value_error_with_the_librarys_message(scene, mesh, tmp_path):
    contour = tmp_path / "short.json"
    contour.write_text('{"contours": [{"closed": true, "points": [[0,0,0],[1,0,0]]}]}')
    expected = cli("extract", scene / "mesh.ply", "--contour", contour, "-o", tmp_path / "x",
                   check=False)
    assert expected.returncode == 3
    with pytest.raises(ValueError) as error:
        reliefseg.extract(mesh, contour)
    assert str(error.value) in expected.stderr
    with pytest.raises(ValueError, match="method 'fast' is not one of auto, classify, smooth"):
        reliefseg.extract(mesh, contour, method="fast")
    with pytest.raises(ValueError, match="needs training spots"):
        reliefseg.extract(mesh, scene / "contour.json", method="classify")
    with pytest.raises(ValueError, match="relief spot"):
        reliefseg.classify(mesh, {"relief": [{"center": [1e6, 0, 0], "radius": 2}],
                                  "background": [{"vertex": 0, "radius": 2}]})
    with pytest.raises(TypeError, match="unexpected keyword argument 'radious'"):
        reliefseg.classify(mesh, scene / "spots.json", radious=2)


def test_progress_reaches_a_python_callable(scene, mesh):
    stages = []
    reliefseg.extract(mesh, scene / "contour.json", method="smooth", progress=stages.append)
    assert stages[0] == "smoothing and moving the snakes" and "cutting the relief out" in stages


def test_an_exception_in_the_progress_callable_stops_the_run(scene, mesh):
    def stop(stage):
        raise KeyboardInterrupt(stage)

    with pytest.raises(KeyboardInterrupt, match="smoothing and moving the snakes"):
        reliefseg.extract(mesh, scene / "contour.json", method="smooth", progress=stop)
    x = reliefseg.extract(mesh, scene / "contour.json", method="smooth")  # the module goes on
    assert x.failure is None


def test_the_gil_is_released_while_the_library_runs(scene, mesh):
    # Python code in this thread keeps running while another thread extracts: with the GIL
    # held through the C++ (about a second), the loop would not advance until it returned.
    done = threading.Event()
    started = threading.Event()

    def work():
        started.set()
        reliefseg.extract(mesh, scene / "contour.json", method="smooth")
        done.set()

    thread = threading.Thread(target=work)
    thread.start()
    started.wait()
    spins = 0
    while not done.is_set():
        spins += 1
    thread.join()
    assert spins > 100000


def test_relief_base_and_transfer_give_the_clis_results(scene, mesh, tmp_path):
    cli("relief-base", scene / "mesh.ply", "--labels", scene / "gt_labels.txt", "-o",
        tmp_path / "base")
    b = reliefseg.relief_base(mesh, read_labels(scene / "gt_labels.txt"))
    np.testing.assert_allclose(b.height, np.load(tmp_path / "base" / "height.npy")[:, 0],
                               atol=1e-5)
    np.testing.assert_array_equal(np.isnan(b.height_map),
                                  np.isnan(np.load(tmp_path / "base" / "heightmap.npy")))
    assert b.period_measured and b.base.n_faces == b.relief.n_faces
    # The bird onto a plane 200 mm square, from the library and from the CLI.
    target_path = tmp_path / "plane.obj"
    xs, ys = np.meshgrid(np.linspace(0, 200, 41), np.linspace(0, 200, 41))
    vertices = np.c_[xs.ravel(), ys.ravel(), np.zeros(xs.size)]
    quads = [(j * 41 + i, j * 41 + i + 1, (j + 1) * 41 + i + 1, (j + 1) * 41 + i)
             for j in range(40) for i in range(40)]
    faces = [f for a, b0, c, d in quads for f in ((a, b0, c), (a, c, d))]
    target = reliefseg.Mesh.from_arrays(vertices, faces)
    target.write(target_path)
    t = reliefseg.transfer(b.height_map, b.pixel, target, [100, 100, 3], rotate=30)
    cli("transfer", tmp_path / "base", "--onto", target_path, "--at", "100,100,3", "--rotate", "30",
        "-o", tmp_path / "moved")
    moved = reliefseg.read_mesh(tmp_path / "moved" / "mesh.ply")
    assert t.mesh.n_vertices == moved.n_vertices
    np.testing.assert_array_equal(t.labels, read_labels(tmp_path / "moved" / "labels.txt"))
    # On the plane z = 0 every vertex stands at the height it was given.
    np.testing.assert_allclose(t.mesh.vertices[:, 2], t.height, atol=1e-9)
    with pytest.raises(ValueError, match="farther than 5%"):
        reliefseg.transfer(b.height_map, b.pixel, target, [100, 100, 100])
