"""Batch runs of reliefseg over many scans on Dask (docs/python.md).

    python3 -m reliefseg.batch manifest.csv -o OUT [--scheduler tcp://host:8786]

One task per manifest row, each writing OUT/<name>/; a bad or failed scan is a row of the
summary (OUT/summary.csv, OUT/summary.json), never the end of the batch. Without --scheduler a
dask.distributed.LocalCluster runs on this machine with one thread per worker, so that a worker
holds one scan at a time.

The manifest is CSV with a header; paths are relative to the manifest's folder:
    name      the output folder's name (default: the row's number)
    mesh      the scan (OFF, OBJ, PLY, STL); required
    job       extract (default), classify or partition
    contour   contour.json (extract)
    spots     spots.json (classify; extract's auto and classify methods)
    method    auto (default), smooth or classify (extract)
    k         parts (partition; default automatic)
    truth     per-vertex labels to score the relief against (kappa in the summary)
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

SUMMARY_FIELDS = ["name", "job", "status", "reason", "seconds", "relief_vertices", "parts",
                  "kappa", "error"]


def _write_atomically(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.tmp-")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _labels_text(labels) -> str:
    return "".join(f"{int(x)}\n" for x in labels)


def _read_labels(path: Path) -> list[int]:
    return [int(line) for line in path.read_text().split()]


def run_row(row: dict[str, str], base: str, out: str) -> dict[str, Any]:
    """Runs one manifest row and writes its folder; returns its summary row. Bad input and
    results that fail their checks are summary rows; anything else raises, so Dask retries."""
    import reliefseg

    start = time.perf_counter()
    name = row["name"]
    job = row.get("job") or "extract"
    folder = Path(out) / name
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "report.json").unlink(missing_ok=True)  # the set's last file: absent = incomplete
    summary: dict[str, Any] = {"name": name, "job": job, "status": "ok"}

    def path(column: str) -> Path | None:
        value = (row.get(column) or "").strip()
        return Path(base, value) if value else None

    try:
        if path("mesh") is None:
            raise ValueError("the row names no mesh")
        mesh = reliefseg.read_mesh(path("mesh"))
        if job == "extract":
            if path("contour") is None:
                raise ValueError("extract needs a contour")
            spots = path("spots")
            result = reliefseg.extract(mesh, path("contour"), spots=spots,
                                       method=row.get("method") or "auto")
            report = result.report
            if result.failure is not None:
                summary.update(status="no result", reason=result.failure_reason,
                               error=result.failure)
            else:
                result.relief.write(folder / "relief.ply")
                result.background.write(folder / "background.ply")
                _write_atomically(folder / "labels.txt", _labels_text(result.labels))
                summary["relief_vertices"] = int(result.labels.sum())
        elif job == "classify":
            if path("spots") is None:
                raise ValueError("classify needs spots")
            result = reliefseg.classify(mesh, path("spots"))
            report = result.report
            _write_atomically(folder / "classification.txt", _labels_text(result.labels))
            summary["relief_vertices"] = int(result.labels.sum())
        elif job == "partition":
            result = reliefseg.partition(mesh, k=int(row.get("k") or 0))
            report = {"parts": result.parts, "fs_level_faces": result.fs_level_faces}
            _write_atomically(folder / "faces.seg", _labels_text(result.labels))
            summary["parts"] = result.parts
        else:
            raise ValueError(f"job '{job}' is not one of extract, classify, partition")
        truth = path("truth")
        if truth is not None and job != "partition" and result.labels is not None:
            summary["kappa"] = reliefseg.score(_read_labels(truth), result.labels)["kappa"]
    except (ValueError, OSError) as e:  # the user's input: retrying cannot help
        summary.update(status="error", reason="bad input", error=str(e))
        report = {"error": str(e)}
    summary["seconds"] = round(time.perf_counter() - start, 3)
    report = dict(report, batch=summary)
    _write_atomically(folder / "report.json", json.dumps(report, indent=1) + "\n")
    return summary


def read_manifest(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "mesh" not in rows[0]:
        raise ValueError(f"{path}: a CSV with a header naming at least the column 'mesh'")
    names = set()
    for i, row in enumerate(rows):
        row["name"] = (row.get("name") or "").strip() or f"row-{i + 1}"
        if row["name"] in names or "/" in row["name"] or row["name"] in (".", ".."):
            raise ValueError(f"{path}: row {i + 1}: name '{row['name']}' is repeated or not a "
                             "folder name")
        names.add(row["name"])
    return rows


def run_batch(manifest: Path, out: Path, client, retries: int = 2,
              progress=sys.stderr) -> list[dict[str, Any]]:
    """Submits every row to the client's cluster and gathers the summary, in manifest order.
    A task that still raises after `retries` retries (a crashed worker, say) is an error row."""
    from dask.distributed import as_completed

    rows = read_manifest(manifest)
    out.mkdir(parents=True, exist_ok=True)
    base = str(manifest.resolve().parent)
    futures = {client.submit(run_row, row, base, str(out.resolve()), key=f"reliefseg-{row['name']}",
                             retries=retries, pure=False): row for row in rows}
    done: dict[str, dict[str, Any]] = {}
    for k, future in enumerate(as_completed(futures), start=1):
        row = futures[future]
        try:
            summary = future.result()
        except Exception as e:  # noqa: BLE001 - every failure is the row's, not the batch's
            summary = {"name": row["name"], "job": row.get("job") or "extract",
                       "status": "error", "reason": type(e).__name__, "error": str(e)}
        done[row["name"]] = summary
        if progress is not None:
            bar = "#" * (30 * k // len(rows))
            print(f"\r[{bar:<30}] {k}/{len(rows)} {row['name']}: {summary['status']}",
                  end="" if k < len(rows) else "\n", file=progress, flush=True)
    summaries = [done[row["name"]] for row in rows]
    with open(out / "summary.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=SUMMARY_FIELDS)
        writer.writeheader()
        for s in summaries:
            writer.writerow({k: s.get(k, "") for k in SUMMARY_FIELDS})
    _write_atomically(out / "summary.json", json.dumps(summaries, indent=1) + "\n")
    return summaries


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m reliefseg.batch", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("manifest", type=Path)
    parser.add_argument("-o", "--out", type=Path, required=True)
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster workers (default: one per core)")
    parser.add_argument("--retries", type=int, default=2,
                        help="retries of a task that raised (not of bad input)")
    args = parser.parse_args(argv)
    from dask.distributed import Client, LocalCluster

    try:
        rows = read_manifest(args.manifest)
    except (OSError, ValueError) as e:
        print(f"reliefseg.batch: error: {e}", file=sys.stderr)
        return 3
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=min(args.workers, len(rows)), threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    with client:
        summaries = run_batch(args.manifest, args.out, client, retries=args.retries)
    failed = [s for s in summaries if s["status"] != "ok"]
    print(f"reliefseg.batch: {len(summaries) - len(failed)} of {len(summaries)} done, "
          f"{len(failed)} failed; summary in {args.out / 'summary.csv'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
