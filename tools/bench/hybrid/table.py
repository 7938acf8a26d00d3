#!/usr/bin/env python3
"""The hybrid benchmark's table, from what run.sh left in its work folder (standard library only).

    table.py --work DIR --scenes castle-P30,Herz-Jesus-P25,model_house [--csv FILE] [--md FILE]

Reads, per scene, WORK/<scene>/runs/<configuration>/compare_out.json (compare_cameras.py's report of
the kept output), time_<step>.<k>.json (timed.py, one per repeat) and compare_<step>.repeatK.json
(the later repeats' reports), and writes one row per configuration: camera-centre RMS / median / max
(mm for the Strecha scenes, the reference's units for the house), rotation RMS / median (degrees)
and the rotation error's common offset beside the per-camera RMS left without it, the final
intrinsics (mean over images), the median wall time and its ratio to configuration (c)'s in the same
run, and how far the repeats' centre RMS strayed from the first run's.
Defaults: WORK/results.csv and WORK/results.md.
"""

import argparse
import csv
import glob
import json
import os
import statistics
import sys

# configuration folder -> (key, what it is, the steps timed, in order)
CONFIGS = [
    ("a_colmap", "a", "COLMAP's model as is", []),
    ("b_points_pp_held", "b", "refine --refine-poses --refine-intrinsics --loss none (points, pp held)", ["out"]),
    ("c_points_pp", "c", "b + --refine-principal-point (plain loss)", ["out"]),
    ("d_points_pp_cauchy", "d", "c with --loss cauchy:1", ["out"]),
    ("k_points_pp_auto", "k", "c with the default loss (auto)", ["out"]),
    ("e_colmap_ba_pp", "e", "colmap bundle_adjuster, focal+pp+k+poses", ["out"]),
    ("f_map_lines", "f0", "map-lines on COLMAP's model (cameras unchanged)", ["lines"]),
    ("f1_lines_pp", "f1", "map-lines, then refine lines+points, pp freed, plain loss", ["out"]),
    ("f2_lines_pp_cauchy", "f2", "map-lines, then refine lines+points, pp freed, cauchy:1", ["out"]),
    ("f3_lines_pp_kind_losses", "f3", "map-lines, then refine lines+points, pp freed, plain points, cauchy:1 lines", ["out"]),
    ("f4_lines_pp_auto", "f4", "map-lines, then refine lines+points, pp freed, default loss (auto)", ["out"]),
    ("i_points_pp_filter", "i", "c + --filter-outliers (plain loss, filtered between two passes)", ["out"]),
    ("j_lines_pp_filter", "j", "map-lines, then refine lines+points, pp freed, plain loss, --filter-outliers", ["out"]),
    ("j2_lines_pp_filter_line_cauchy", "j2", "j + cauchy:1 on lines", ["out"]),
    ("g_run_images", "g", "run --images (one command, lines), pp freed, default loss", ["out"]),
    ("h_run_no_images", "h", "run without --images (points only), pp freed, default loss", ["out"]),
    ("m_run_images_polarity_samples", "m", "g with --polarity --edge-samples 6", ["out"]),
    ("l1_limap_points", "l1", "LIMAP 2.0's adjuster on f's map, points only, pp freed, its defaults", ["out"]),
    ("l2_limap_lines", "l2", "LIMAP 2.0's hybrid adjuster on f's map, points + lines, pp freed, its defaults", ["out"]),
]

FIELDS = ["scene", "config", "description", "paired", "center_rms", "center_median", "center_max",
          "rot_rms_deg", "rot_median_deg", "focal", "cx", "cy", "k", "lines3D", "time_s", "time_vs_c",
          "time_total_s", "repeats", "repeat_rms_spread", "rot_offset_deg", "rot_offset_free_rms_deg"]


def load(path):
    with open(path, "r", encoding="utf-8") as f:
        return json.load(f)


def median_time(run_dir, step):
    times = [load(p)["wall_s"] for p in sorted(glob.glob(os.path.join(run_dir, "time_%s.*.json" % step)))]
    return (statistics.median(times), len(times)) if times else (None, 0)


def count_lines3D(model_dir):
    path = os.path.join(model_dir, "lines3D.txt")
    if not os.path.isfile(path):
        return None
    with open(path, "r", encoding="utf-8") as f:
        return sum(1 for line in f if line.strip() and not line.startswith("#"))


def rows_for_scene(work, scene):
    runs = os.path.join(work, scene, "runs")
    rows = []
    times = {}
    for folder, key, description, steps in CONFIGS:
        run_dir = os.path.join(runs, folder)
        if not os.path.isdir(run_dir):
            continue
        row = {"scene": scene, "config": key, "description": description}
        report_path = os.path.join(run_dir, "compare_out.json")
        if os.path.isfile(report_path):
            report = load(report_path)
            row.update(paired=report["paired"], center_rms=report["center"]["rms"],
                       center_median=report["center"]["median"], center_max=report["center"]["max"],
                       rot_rms_deg=report["rotation_deg"]["rms"], rot_median_deg=report["rotation_deg"]["median"])
            # The rotation error's common part (a principal point wrong for every image tilts every view
            # alike) and what is left per camera (compare_cameras.py): lines can improve the second and
            # worsen the first, which the RMS alone hides.
            if "rotation_offset_deg" in report:
                row.update(rot_offset_deg=report["rotation_offset_deg"],
                           rot_offset_free_rms_deg=report["rotation_offset_free_deg"]["rms"])
            mean = report["intrinsics"]["estimate"]["mean"]
            cams = report["intrinsics"]["estimate"]["cameras"]
            row.update(focal=mean["fx"], cx=mean["cx"], cy=mean["cy"],
                       k=cams[0]["extra"][0] if len(cams) == 1 and cams[0]["extra"] else None)
            spreads = []
            for p in glob.glob(os.path.join(run_dir, "compare_out.repeat*.json")):
                spreads.append(abs(load(p)["center"]["rms"] - report["center"]["rms"]))
            row["repeat_rms_spread"] = max(spreads) if spreads else None
        for step in steps:
            t, n = median_time(run_dir, step)
            if t is not None:
                row["time_s"] = t
                row["repeats"] = n
        row["lines3D"] = count_lines3D(os.path.join(run_dir, steps[-1] if steps else "out"))
        times[key] = row.get("time_s")
        rows.append(row)
    base = times.get("c")
    for row in rows:
        t = row.get("time_s")
        total = t
        if row["config"] in ("f1", "f2", "f3", "f4", "j", "j2") and t is not None and times.get("f0") is not None:
            total = t + times["f0"]  # the line map is part of the configuration's cost
        row["time_total_s"] = total
        if base and total is not None:
            row["time_vs_c"] = total / base
    return rows


def fmt(value, digits):
    if value is None or value == "":
        return ""
    if isinstance(value, float):
        return "%.*f" % (digits, value)
    return str(value)


def markdown(rows, units):
    out = []
    scene = None
    for row in rows:
        if row["scene"] != scene:
            scene = row["scene"]
            out.append("")
            out.append("### %s (centre errors in %s)" % (scene, units.get(scene, "reference units")))
            out.append("")
            out.append("| | configuration | centre RMS | median | max | rot. RMS (°) | rot. median (°) "
                       "| rot. offset + per camera (°) | f | cx | cy | k | 3D lines | time (s) | time / (c) |")
            out.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        digits = 1 if units.get(scene) == "mm" else 4
        split = ""
        if row.get("rot_offset_deg") is not None:
            split = "%s + %s" % (fmt(row["rot_offset_deg"], 3), fmt(row["rot_offset_free_rms_deg"], 3))
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            row["config"], row["description"], fmt(row.get("center_rms"), digits),
            fmt(row.get("center_median"), digits), fmt(row.get("center_max"), digits),
            fmt(row.get("rot_rms_deg"), 3), fmt(row.get("rot_median_deg"), 3), split, fmt(row.get("focal"), 1),
            fmt(row.get("cx"), 1), fmt(row.get("cy"), 1), fmt(row.get("k"), 4), fmt(row.get("lines3D"), 0),
            fmt(row.get("time_total_s"), 2), fmt(row.get("time_vs_c"), 2)))
    return "\n".join(out) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--work", required=True)
    parser.add_argument("--scenes", required=True)
    parser.add_argument("--csv")
    parser.add_argument("--md")
    args = parser.parse_args(argv)
    units = {"castle-P30": "mm", "Herz-Jesus-P25": "mm", "model_house": "VGG's units"}
    rows = []
    for scene in args.scenes.split(","):
        rows.extend(rows_for_scene(args.work, scene))
        truth = os.path.join(args.work, scene, "runs", "a_colmap", "compare_out.json")
        if os.path.isfile(truth):
            ref = load(truth)["intrinsics"]["reference"]["mean"]
            rows.append({"scene": scene, "config": "truth", "description": "ground truth (mean over images)",
                         "focal": ref["fx"], "cx": ref["cx"], "cy": ref["cy"]})
    csv_path = args.csv or os.path.join(args.work, "results.csv")
    md_path = args.md or os.path.join(args.work, "results.md")
    with open(csv_path, "w", encoding="utf-8", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in row.items()})
    text = markdown(rows, units)
    with open(md_path, "w", encoding="utf-8") as f:
        f.write(text)
    sys.stdout.write(text)
    print("\nwrote %s and %s" % (csv_path, md_path))
    return 0


if __name__ == "__main__":
    sys.exit(main())
