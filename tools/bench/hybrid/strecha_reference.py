#!/usr/bin/env python3
"""The ground-truth cameras of a Strecha et al. 2008 scene as a COLMAP text model, numpy only.

    strecha_reference.py --scene DIR --output DIR [--image-scale 0.5]

DIR holds `images/` and `gt_cameras/<image>.camera`. A camera file (Strecha's format) has 3 rows of
K, one row of distortion, 3 rows of R, the centre C, then width height, for the original images.
R maps camera axes to world axes, so cam_from_world is Rᵀ and t = −Rᵀ C; a world point X projects as
K Rᵀ (X − C). The images here are downscaled by `--image-scale` (0.5: halved), so K's first two rows
are scaled by it: a PINHOLE camera fx fy cx cy per image (the principal point scaled with the same
factor; under the pixel-corner convention that is exact, under the pixel-centre one it is off by a
quarter pixel, far below what is measured). The size written is the scaled one, checked against the
JPEG's own header when the image is there.

Writes OUTPUT/cameras.txt (one PINHOLE camera per image), OUTPUT/images.txt (poses, empty keypoint
lines) and an empty OUTPUT/points3D.txt. Image names are the JPEG file names, as COLMAP names them.
"""

import argparse
import os
import struct
import sys

import numpy as np

import colmap_model


def read_strecha_camera(path):
    with open(path, "r", encoding="utf-8") as f:
        rows = [line.split() for line in f if line.strip()]
    try:
        values = [[float(v) for v in row] for row in rows]
        K = np.array(values[0:3])
        distortion = np.array(values[3])
        R = np.array(values[4:7])
        C = np.array(values[7])
        width, height = int(values[8][0]), int(values[8][1])
    except (IndexError, ValueError) as error:
        raise ValueError("%s: not a Strecha camera file (%s)" % (path, error))
    if K.shape != (3, 3) or R.shape != (3, 3) or C.shape != (3,):
        raise ValueError("%s: not a Strecha camera file (K, R or C has the wrong shape)" % path)
    if abs(np.linalg.det(R) - 1.0) > 1e-3 or np.abs(R.T @ R - np.eye(3)).max() > 1e-3:
        raise ValueError("%s: R is not a rotation (det %.6f)" % (path, np.linalg.det(R)))
    if np.any(distortion != 0):
        raise ValueError("%s: non-zero distortion %s (the images are said to be undistorted)"
                         % (path, distortion))
    return K, R, C, width, height


def jpeg_size(path):
    """(width, height) from a JPEG's start-of-frame marker, or None when it is not found."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:2] != b"\xff\xd8":
        return None
    i = 2
    while i + 4 <= len(data):
        if data[i] != 0xFF:
            i += 1
            continue
        marker = data[i + 1]
        if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7 or marker == 0xFF:
            i += 1 if marker == 0xFF else 2
            continue
        (length,) = struct.unpack(">H", data[i + 2:i + 4])
        if marker in (0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF):
            height, width = struct.unpack(">HH", data[i + 5:i + 9])
            return width, height
        i += 2 + length
    return None


def build_reference(scene, image_scale=0.5):
    """Lists (cameras, images) for colmap_model.write_model_text."""
    camera_dir = os.path.join(scene, "gt_cameras")
    image_dir = os.path.join(scene, "images")
    files = sorted(f for f in os.listdir(camera_dir) if f.endswith(".camera"))
    if not files:
        raise ValueError("%s: no .camera files" % camera_dir)
    cameras, images = [], []
    for index, file in enumerate(files, 1):
        name = file[:-len(".camera")]
        K, R_world_from_cam, C, width, height = read_strecha_camera(os.path.join(camera_dir, file))
        if abs(K[0, 1]) > 1e-9 * abs(K[0, 0]) or K[1, 0] != 0 or K[2, 0] != 0 or K[2, 1] != 0 \
                or abs(K[2, 2] - 1.0) > 1e-12:
            raise ValueError("%s: K is not [fx 0 cx; 0 fy cy; 0 0 1] (skew or scale)" % file)
        fx, fy, cx, cy = (image_scale * K[0, 0], image_scale * K[1, 1], image_scale * K[0, 2],
                          image_scale * K[1, 2])
        w, h = int(round(width * image_scale)), int(round(height * image_scale))
        image_path = os.path.join(image_dir, name)
        if os.path.isfile(image_path):
            size = jpeg_size(image_path)
            if size is not None and size != (w, h):
                raise ValueError("%s is %d x %d, but the camera file scaled by %g says %d x %d"
                                 % (image_path, size[0], size[1], image_scale, w, h))
        R_cam_from_world = R_world_from_cam.T
        t = -R_cam_from_world @ C
        cameras.append(colmap_model.Camera(index, "PINHOLE", w, h, [fx, fy, cx, cy]))
        images.append(colmap_model.Image(index, colmap_model.rotation_to_quaternion(R_cam_from_world),
                                         t, index, name))
    return cameras, images


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", required=True, help="a Strecha scene: images/ and gt_cameras/")
    parser.add_argument("--output", required=True, help="the model directory to write")
    parser.add_argument("--image-scale", type=float, default=0.5,
                        help="the images' size over the camera files' (0.5: halved)")
    args = parser.parse_args(argv)
    try:
        cameras, images = build_reference(args.scene, args.image_scale)
    except (ValueError, OSError) as error:
        print("strecha_reference: %s" % error, file=sys.stderr)
        return 1
    colmap_model.write_model_text(args.output, cameras, images)
    print("wrote %s: %d images, PINHOLE cameras" % (args.output, len(images)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
