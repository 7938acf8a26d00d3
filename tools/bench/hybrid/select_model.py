#!/usr/bin/env python3
"""Pick the largest of COLMAP mapper's sub-models and copy it to the benchmark's model folder.

    select_model.py --sparse DIR --images DIR --output DIR --report FILE.json

DIR/0, DIR/1, ... are the mapper's sub-models; the largest is the one with the most registered
images (then the most 3D points). When there are several, it says so (stdout and the report), with
every sub-model's size; the report also lists the images of --images that the chosen model did not
register.
"""

import argparse
import json
import os
import shutil
import sys

import colmap_model

IMAGE_EXTENSIONS = (".jpg", ".jpeg", ".png", ".pgm", ".ppm", ".tif", ".tiff", ".bmp")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sparse", required=True)
    parser.add_argument("--images", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("--report", required=True)
    args = parser.parse_args(argv)
    candidates = []
    if os.path.isdir(args.sparse):
        for entry in sorted(os.listdir(args.sparse)):
            path = os.path.join(args.sparse, entry)
            if os.path.isfile(os.path.join(path, "images.bin")) or os.path.isfile(os.path.join(path, "images.txt")):
                model = colmap_model.read_model(path)
                candidates.append({"sub_model": entry, "path": path, "images": len(model.images),
                                   "points3D": model.num_points3D,
                                   "names": sorted(im.name for im in model.images.values())})
    if not candidates:
        print("select_model: the mapper wrote no model under %s" % args.sparse, file=sys.stderr)
        return 1
    best = max(candidates, key=lambda c: (c["images"], c["points3D"]))
    all_images = sorted(f for f in os.listdir(args.images) if f.lower().endswith(IMAGE_EXTENSIONS))
    unregistered = sorted(set(all_images) - set(best["names"]))
    if os.path.isdir(args.output):
        shutil.rmtree(args.output)
    os.makedirs(args.output)
    for name in os.listdir(best["path"]):
        if name.split(".")[0] in ("cameras", "images", "points3D"):
            shutil.copy2(os.path.join(best["path"], name), os.path.join(args.output, name))
    report = {"sub_models": [{k: v for k, v in c.items() if k != "names"} for c in candidates],
              "chosen": best["sub_model"], "images_in_folder": len(all_images),
              "registered": best["images"], "points3D": best["points3D"], "unregistered": unregistered}
    with open(args.report, "w", encoding="utf-8") as f:
        json.dump(report, f, indent=1)
    if len(candidates) > 1:
        print("the mapper made %d sub-models (%s); taking the largest, %s"
              % (len(candidates), ", ".join("%s: %d images, %d points" % (c["sub_model"], c["images"], c["points3D"])
                                            for c in candidates), best["sub_model"]))
    print("model: %d of %d images registered, %d points%s"
          % (best["images"], len(all_images), best["points3D"],
             "; not registered: " + " ".join(unregistered) if unregistered else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
