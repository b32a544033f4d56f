"""python3 -m reliefseg.batch: a manifest of scans on a two-worker LocalCluster; a broken scan
is a row of the summary, not the end of the batch."""

import csv
import json
import subprocess
import sys

import pytest

from conftest import DATA, cli


@pytest.fixture(scope="module")
def manifest(tmp_path_factory):
    folder = tmp_path_factory.mktemp("batch")
    for seed in (1, 3):
        cli("synth", "bird-dimples", "--vertices", 12000, "--seed", seed, "-o", folder / f"s{seed}")
    (folder / "broken.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")  # the file ends early
    rows = [
        {"name": "smooth-1", "mesh": "s1/mesh.ply", "contour": "s1/contour.json",
         "method": "smooth", "truth": "s1/gt_labels.txt"},
        {"name": "smooth-3", "mesh": "s3/mesh.ply", "contour": "s3/contour.json",
         "method": "smooth"},
        {"name": "broken", "mesh": "broken.off", "contour": "s1/contour.json"},
        {"name": "classify-1", "job": "classify", "mesh": "s1/mesh.ply", "spots": "s1/spots.json"},
        {"name": "parts-4", "job": "partition", "mesh": str(DATA / "psb-dev" / "off" / "1.off"),
         "k": "4"},
        {"name": "parts-auto", "job": "partition", "mesh": "s3/mesh.ply"},
    ]
    fields = ["name", "job", "mesh", "contour", "spots", "method", "k", "truth"]
    with open(folder / "manifest.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    return folder / "manifest.csv"


def test_a_batch_with_a_broken_scan_finishes_with_the_others(manifest, tmp_path):
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, "-m", "reliefseg.batch", manifest, "-o", out,
                          "--workers", "2"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert "5 of 6 done, 1 failed" in run.stderr
    with open(out / "summary.csv", newline="") as f:
        summary = {row["name"]: row for row in csv.DictReader(f)}
    assert list(summary) == ["smooth-1", "smooth-3", "broken", "classify-1", "parts-4",
                             "parts-auto"]
    assert summary["broken"]["status"] == "error" and "broken.off" in summary["broken"]["error"]
    for name in ("smooth-1", "smooth-3", "classify-1", "parts-4", "parts-auto"):
        assert summary[name]["status"] == "ok", summary[name]
        report = json.loads((out / name / "report.json").read_text())
        assert report["batch"]["status"] == "ok"
    assert float(summary["smooth-1"]["kappa"]) > 0.9
    assert (out / "smooth-1" / "relief.ply").exists() and (out / "smooth-1" / "labels.txt").exists()
    assert summary["parts-4"]["parts"] == "4"
    assert json.loads((out / "summary.json").read_text())[2]["status"] == "error"


def test_a_manifest_without_a_mesh_column_is_refused(tmp_path):
    (tmp_path / "m.csv").write_text("name,scan\na,b.off\n")
    run = subprocess.run([sys.executable, "-m", "reliefseg.batch", tmp_path / "m.csv", "-o",
                          tmp_path / "out"], capture_output=True, text=True)
    assert run.returncode == 3 and "column 'mesh'" in run.stderr


def test_a_task_that_raises_is_retried_and_a_bad_scan_is_not(manifest, tmp_path, monkeypatch):
    # A worker's transient failure (here the reader raising RuntimeError once) is retried; bad
    # input (ValueError) is the row's error at once. Threads, so that the patch reaches the
    # worker.
    import reliefseg
    from dask.distributed import Client, LocalCluster
    from reliefseg import batch

    calls = {"n": 0}
    read = reliefseg.read_mesh

    def flaky(path, *args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 1:
            raise RuntimeError("worker lost")
        return read(path, *args, **kwargs)

    monkeypatch.setattr(reliefseg, "read_mesh", flaky)
    with open(manifest, newline="") as f:
        rows = [row for row in csv.DictReader(f) if row["name"] in ("smooth-1", "broken")]
    small = tmp_path / "m.csv"
    with open(small, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    for name in ("s1", "broken.off"):  # the rows' paths are relative to the manifest's folder
        (tmp_path / name).symlink_to(manifest.parent / name)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        summary = batch.run_batch(small, tmp_path / "out", client, retries=1, progress=None)
    assert [s["status"] for s in summary] == ["ok", "error"]
    assert calls["n"] == 3  # smooth-1 twice, broken once
