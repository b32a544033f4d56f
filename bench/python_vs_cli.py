"""The Python module against the CLI: a notebook-style loop over scans, and the cost of numpy
arrays in and out at a large scan (docs/performance.md).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_vs_cli.py build/release/reliefseg
        [--count 20] [--vertices 60000] [--large 1000000]

The loop: `synth bird-dimples --seed S` (S = 1..count), then per scene, alternately, the CLI's
`extract` (a process: read, extract by auto with the spots, write) and the same in Python
(read_mesh, extract, write relief.ply, background.ply, labels.txt, report.json); the sums of
wall seconds. --large: a mesh from arrays against reading its file, and the extraction.
"""

import argparse
import json
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import reliefseg


def python_extract(scene: Path, out: Path) -> None:
    mesh = reliefseg.read_mesh(scene / "mesh.ply")
    x = reliefseg.extract(mesh, scene / "contour.json", spots=scene / "spots.json")
    out.mkdir(parents=True, exist_ok=True)
    if x.failure is None:
        x.relief.write(out / "relief.ply")
        x.background.write(out / "background.ply")
        np.savetxt(out / "labels.txt", x.labels, fmt="%d")
    (out / "report.json").write_text(json.dumps(x.report, indent=1) + "\n")


def loop(cli: str, count: int, vertices: int, work: Path) -> None:
    scenes = []
    for seed in range(1, count + 1):
        scene = work / f"s{seed}"
        subprocess.run([cli, "-q", "synth", "bird-dimples", "--vertices", str(vertices),
                        "--seed", str(seed), "-o", scene], check=True)
        scenes.append(scene)
    seconds = {"cli": 0.0, "python": 0.0}
    per_scene = []
    for k, scene in enumerate(scenes):
        runs = [("cli", lambda: subprocess.run(
                    [cli, "-q", "extract", scene / "mesh.ply", "--contour", scene / "contour.json",
                     "--spots", scene / "spots.json", "-o", scene / "cli"], capture_output=True)),
                ("python", lambda: python_extract(scene, scene / "python"))]
        took = {}
        for name, run in runs if k % 2 == 0 else reversed(runs):
            start = time.perf_counter()
            run()
            took[name] = time.perf_counter() - start
            seconds[name] += took[name]
        per_scene.append(took)
    for scene in scenes:  # the same results both ways
        a, b = scene / "cli" / "labels.txt", scene / "python" / "labels.txt"
        assert a.exists() == b.exists() and (not a.exists() or a.read_text() == b.read_text())
    for k, took in enumerate(per_scene):
        print(f"  seed {k + 1}: CLI {took['cli']:.2f} s, Python {took['python']:.2f} s")
    print(f"{count} scenes of {vertices} vertices: CLI {seconds['cli']:.2f} s, Python "
          f"{seconds['python']:.2f} s ({100 * (seconds['python'] / seconds['cli'] - 1):+.1f}%)")


def large(cli: str, vertices: int, work: Path) -> None:
    scene = work / "large"
    subprocess.run([cli, "-q", "synth", "bird-dimples", "--vertices", str(vertices), "-o", scene],
                   check=True)
    start = time.perf_counter()
    mesh = reliefseg.read_mesh(scene / "mesh.ply")
    read = time.perf_counter() - start
    v, f = np.array(mesh.vertices), np.array(mesh.faces)
    start = time.perf_counter()
    again = reliefseg.Mesh.from_arrays(v, f)
    arrays_in = time.perf_counter() - start
    start = time.perf_counter()
    x = reliefseg.extract(again, scene / "contour.json", method="smooth")
    total = time.perf_counter() - start
    print(f"{mesh.n_vertices} vertices: read_mesh {read:.2f} s, from_arrays {arrays_in:.2f} s, "
          f"extract {total:.2f} s ({x.failure or 'relief'})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cli")
    parser.add_argument("--count", type=int, default=20)
    parser.add_argument("--vertices", type=int, default=60000)
    parser.add_argument("--large", type=int, default=0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        loop(args.cli, args.count, args.vertices, Path(work))
        if args.large:
            large(args.cli, args.large, Path(work))


if __name__ == "__main__":
    main()
