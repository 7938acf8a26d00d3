#!/usr/bin/env python3
"""plucker's surface evaluation (`plucker evaluate --reference-points/--reference-mesh`) against LIMAP's
own evaluator (pylimap 2.0, `limap.evaluation.PointCloudEvaluator` / `MeshEvaluator`) on the same line
maps and the same ground truth, printed side by side.

Run it with a Python that has pylimap (kept outside the repository, e.g. a venv made by
`python3 -m venv /work/bench-dense/venv && /work/bench-dense/venv/bin/pip install pylimap==2.0.0`):

    /work/bench-dense/venv/bin/python tools/bench/dense/limap_crosscheck.py --plucker build/bin/plucker \
        --work /tmp/limap_crosscheck

The scene is plucker's simulated box (four sides and a top of [-1, 1]^2 x [0, 1.5], read as metres) with
200 lines seen from 12 cameras. The maps: the simulator's exact lines, and two triangulations of its
noisy observations (1 px and 4 px). The ground truth: 1,000,000 points drawn uniformly on the box's
faces with 0.5 mm Gaussian noise (a scanner's cloud, a binary PLY for plucker, the same array for
LIMAP), and the faces as a grid mesh (an OBJ, written in "asset units" of 0.0254 m and scaled back by
both tools: LIMAP's MPAU, plucker's --surface-scale).

LIMAP's side follows its scripts (scripts/eval_hypersim.py, eval_tnt.py, report_error_to_GT): lines of
tracks seen in at least 4 images, and for each threshold the inlier ratio of each line from
ComputeInlierRatio (1000 midpoints), recall = sum(length * ratio), precision = 100 * share of lines
with ratio > 0. plucker's side is `plucker evaluate --min-views 4 --unit mm --tau 1,5,10`, once at
LIMAP's 1000 midpoints (--surface-samples 1000) and once exactly (the default).
"""

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

import limap
import limap.evaluation

TAUS_MM = [1, 5, 10]
MPAU = 0.0254
MIN_VIEWS = 4


def run(cmd):
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{result.stdout}{result.stderr}")
    return result


def box_rectangles():
    """The box's faces as (origin, u, v), as plucker's simulator defines them."""
    return [
        (np.array([-1.0, -1, 0]), np.array([0.0, 2, 0]), np.array([0.0, 0, 1.5])),
        (np.array([1.0, -1, 0]), np.array([0.0, 2, 0]), np.array([0.0, 0, 1.5])),
        (np.array([-1.0, -1, 0]), np.array([2.0, 0, 0]), np.array([0.0, 0, 1.5])),
        (np.array([-1.0, 1, 0]), np.array([2.0, 0, 0]), np.array([0.0, 0, 1.5])),
        (np.array([-1.0, -1, 1.5]), np.array([2.0, 0, 0]), np.array([0.0, 2, 0])),
    ]


def make_cloud(n, noise, rng):
    faces = box_rectangles()
    areas = np.array([np.linalg.norm(np.cross(u, v)) for _, u, v in faces])
    which = rng.choice(len(faces), size=n, p=areas / areas.sum())
    a, b = rng.random(n), rng.random(n)
    points = np.empty((n, 3))
    for k, (o, u, v) in enumerate(faces):
        m = which == k
        points[m] = o + a[m, None] * u + b[m, None] * v
    return points + rng.normal(0.0, noise, size=points.shape)


def write_binary_ply(path, points):
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(points)}\nproperty double x\nproperty double y\nproperty double z\nend_header\n"
    )
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(np.ascontiguousarray(points, dtype="<f8").tobytes())


def write_grid_obj(path, cells, scale):
    lines, base = [], 1
    for o, u, v in box_rectangles():
        for i in range(cells + 1):
            for j in range(cells + 1):
                x = (o + (i / cells) * u + (j / cells) * v) / scale
                lines.append(f"v {x[0]:.17g} {x[1]:.17g} {x[2]:.17g}")
        at = lambda i, j: base + i * (cells + 1) + j  # noqa: E731
        for i in range(cells):
            for j in range(cells):
                lines.append(f"f {at(i, j)} {at(i + 1, j)} {at(i + 1, j + 1)}")
                lines.append(f"f {at(i, j)} {at(i + 1, j + 1)} {at(i, j + 1)}")
        base += (cells + 1) ** 2
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def read_lines3d(path):
    """(id, p1, p2, distinct images) per row of plucker's lines3D.txt."""
    out = []
    with open(path) as f:
        for row in f:
            if row.startswith("#") or not row.strip():
                continue
            v = row.split()
            p1 = np.array([float(x) for x in v[7:10]])
            p2 = np.array([float(x) for x in v[10:13]])
            images = {int(v[i]) for i in range(14, len(v), 2)}
            out.append((int(v[0]), p1, p2, len(images)))
    return out


def limap_report(evaluator, lines):
    """LIMAP's report_error_to_GT on the kept lines: per threshold (recall, precision %, ratios)."""
    segments = [limap.geometry.Line3d(p1, p2) for _, p1, p2, _ in lines]
    lengths = np.array([s.length() for s in segments])
    out = []
    for tau_mm in TAUS_MM:
        ratios = np.array([evaluator.ComputeInlierRatio(s, tau_mm / 1000.0) for s in segments])
        out.append(((lengths * ratios).sum(), 100.0 * (ratios > 0).sum() / len(ratios), ratios))
    return out


def plucker_report(plucker, estimate, surface_args, samples, json_path):
    cmd = [plucker, "evaluate", "--estimate", estimate, *surface_args, "--unit", "mm", "--tau", "1,5,10",
           "--min-views", str(MIN_VIEWS), "--surface-samples", str(samples), "--overwrite", "--json", json_path]
    started = time.time()
    run(cmd)
    elapsed = time.time() - started
    s = json.load(open(json_path))["lines"]["surface"]
    kept = [line for line in s["per_line"] if line["kept"]]
    out = []
    for k in range(len(TAUS_MM)):
        ratios = np.array([line["within"][k] / line["length"] for line in kept])
        out.append((s["recall"][k], 100.0 * s["precision"][k], ratios))
    return out, [line["id"] for line in kept], elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--plucker", required=True, help="the plucker binary (build/bin/plucker)")
    parser.add_argument("--work", required=True, help="a scratch directory (created)")
    parser.add_argument("--points", type=int, default=1000000, help="points in the cloud")
    args = parser.parse_args()
    plucker = os.path.abspath(args.plucker)
    os.makedirs(args.work, exist_ok=True)
    w = lambda name: os.path.join(args.work, name)  # noqa: E731
    print(f"pylimap {limap.__version__}; plucker {run([plucker, '--version']).stdout.splitlines()[0]}")

    run([plucker, "simulate", "--quiet", "--scene", "box", "--views", "12", "--lines", "200", "--points", "300",
         "--overwrite", "--output", w("sim")])
    maps = {"exact": w("sim/reference")}
    for noise in ["1", "4"]:
        run([plucker, "simulate", "--quiet", "--scene", "box", "--views", "12", "--lines", "200", "--points", "300",
             "--noise", noise, "--overwrite", "--output", w("sim" + noise)])
        run([plucker, "triangulate", "--quiet", "--overwrite", "--input", w("sim" + noise + "/input"), "--output",
             w("tri" + noise)])
        maps[f"triangulated, {noise} px"] = w("tri" + noise)

    rng = np.random.default_rng(1)
    cloud = make_cloud(args.points, 0.0005, rng)
    write_binary_ply(w("cloud.ply"), cloud)
    write_grid_obj(w("mesh.obj"), 40, MPAU)
    started = time.time()
    cloud_evaluator = limap.evaluation.PointCloudEvaluator(cloud)
    cloud_evaluator.Build()
    build_time = time.time() - started
    mesh_evaluator = limap.evaluation.MeshEvaluator(w("mesh.obj"), MPAU)
    truths = {
        f"cloud ({args.points} points)": (cloud_evaluator, ["--reference-points", w("cloud.ply")]),
        "mesh (16,000 triangles, MPAU)": (mesh_evaluator,
                                          ["--reference-mesh", w("mesh.obj"), "--surface-scale", str(MPAU)]),
    }
    print(f"LIMAP k-d tree over the cloud built in {build_time:.2f} s")
    print()
    header = ("| map | ground truth | tau | LIMAP R / P | plucker at 1000 midpoints R / P | plucker exact R / P "
              "| lines whose sampled ratio differs | max per-line ratio difference, exact vs LIMAP |")
    print(header)
    print("|" + "---|" * 8)
    worst_sampled = 0.0
    for map_name, estimate in maps.items():
        lines = [line for line in read_lines3d(os.path.join(estimate, "lines3D.txt")) if line[3] >= MIN_VIEWS]
        for truth_name, (evaluator, surface_args) in truths.items():
            started = time.time()
            theirs = limap_report(evaluator, lines)
            limap_time = time.time() - started
            sampled, kept_ids, sampled_time = plucker_report(plucker, estimate, surface_args, 1000, w("sampled.json"))
            exact, _, exact_time = plucker_report(plucker, estimate, surface_args, 0, w("exact.json"))
            if kept_ids != [line[0] for line in lines]:
                sys.exit(f"{map_name}: plucker kept other lines than LIMAP's filter (by distinct images)")
            for k, tau in enumerate(TAUS_MM):
                differ = int(np.sum(np.abs(sampled[k][2] - theirs[k][2]) > 1e-12))
                worst_sampled = max(worst_sampled, abs(sampled[k][0] - theirs[k][0]))
                print(f"| {map_name} ({len(lines)} lines) | {truth_name} | {tau} mm "
                      f"| {theirs[k][0]:.4f} / {theirs[k][1]:.2f} | {sampled[k][0]:.4f} / {sampled[k][1]:.2f} "
                      f"| {exact[k][0]:.4f} / {exact[k][1]:.2f} | {differ} "
                      f"| {np.max(np.abs(exact[k][2] - theirs[k][2])):.4f} |")
            print(f"<!-- {map_name}, {truth_name}: LIMAP {limap_time:.2f} s (Python loop over lines), plucker "
                  f"sampled {sampled_time:.2f} s, exact {exact_time:.2f} s (whole command, file read included) -->")
    print()
    print(f"largest |recall difference|, plucker at 1000 midpoints vs LIMAP: {worst_sampled:.3g} m")


if __name__ == "__main__":
    main()
