"""COLMAP 3.8 sparse models (text and binary) for the hybrid benchmark, numpy only.

Reads what the camera comparison needs — cameras (model, size, parameters) and images (id, name,
camera, cam_from_world pose) — and the number of 3D points, from `cameras`, `images`, `points3D`
(`.txt` or `.bin`, COLMAP's layouts). Writes text models for the reference cameras. It is written
independently of plucker's C++ reader so that the benchmark does not judge plucker by plucker.

Conventions (COLMAP's): a pose is cam_from_world, the quaternion (w, x, y, z) of R_cam_from_world and
the translation t, so that a world point X is at R X + t in the camera; the camera centre is −Rᵀ t.
"""

import os
import struct

import numpy as np

# COLMAP 3.8 camera models: id -> (name, number of parameters). src/base/camera_models.h.
CAMERA_MODELS = {
    0: ("SIMPLE_PINHOLE", 3),
    1: ("PINHOLE", 4),
    2: ("SIMPLE_RADIAL", 4),
    3: ("RADIAL", 5),
    4: ("OPENCV", 8),
    5: ("OPENCV_FISHEYE", 8),
    6: ("FULL_OPENCV", 12),
    7: ("FOV", 5),
    8: ("SIMPLE_RADIAL_FISHEYE", 4),
    9: ("RADIAL_FISHEYE", 5),
    10: ("THIN_PRISM_FISHEYE", 12),
}
MODEL_IDS = {name: model_id for model_id, (name, _) in CAMERA_MODELS.items()}
# Models whose parameters start with one focal length f, cx, cy; all others start with fx, fy, cx, cy.
SINGLE_FOCAL = {"SIMPLE_PINHOLE", "SIMPLE_RADIAL", "RADIAL", "SIMPLE_RADIAL_FISHEYE", "RADIAL_FISHEYE"}


class ModelError(Exception):
    """A model file that cannot be read; the message names the file."""


class Camera:
    def __init__(self, camera_id, model, width, height, params):
        self.camera_id = int(camera_id)
        self.model = model
        self.width = int(width)
        self.height = int(height)
        self.params = np.asarray(params, dtype=float)

    def intrinsics(self):
        """(fx, fy, cx, cy, extra parameters) in pixels, COLMAP's pixel frame."""
        p = self.params
        if self.model in SINGLE_FOCAL:
            return p[0], p[0], p[1], p[2], p[3:]
        return p[0], p[1], p[2], p[3], p[4:]


class Image:
    def __init__(self, image_id, qvec, tvec, camera_id, name):
        self.image_id = int(image_id)
        self.qvec = np.asarray(qvec, dtype=float)
        self.tvec = np.asarray(tvec, dtype=float)
        self.camera_id = int(camera_id)
        self.name = name

    def rotation(self):
        """R_cam_from_world."""
        return quaternion_to_rotation(self.qvec)

    def center(self):
        """The camera centre in world coordinates, −Rᵀ t."""
        return -self.rotation().T @ self.tvec


class Model:
    def __init__(self, cameras, images, num_points3D, path=""):
        self.cameras = cameras  # camera_id -> Camera
        self.images = images  # image_id -> Image
        self.num_points3D = num_points3D
        self.path = path

    def images_by_name(self):
        return {image.name: image for image in self.images.values()}


def quaternion_to_rotation(q):
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def rotation_to_quaternion(R):
    """(w, x, y, z) with w >= 0, from a rotation matrix (Shepperd's method, stable for every R)."""
    R = np.asarray(R, dtype=float)
    trace = np.trace(R)
    candidates = [trace, R[0, 0], R[1, 1], R[2, 2]]
    k = int(np.argmax(candidates))
    if k == 0:
        w = 0.5 * np.sqrt(1.0 + trace)
        q = [w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w)]
    elif k == 1:
        x = 0.5 * np.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        q = [(R[2, 1] - R[1, 2]) / (4 * x), x, (R[0, 1] + R[1, 0]) / (4 * x), (R[0, 2] + R[2, 0]) / (4 * x)]
    elif k == 2:
        y = 0.5 * np.sqrt(1.0 - R[0, 0] + R[1, 1] - R[2, 2])
        q = [(R[0, 2] - R[2, 0]) / (4 * y), (R[0, 1] + R[1, 0]) / (4 * y), y, (R[1, 2] + R[2, 1]) / (4 * y)]
    else:
        z = 0.5 * np.sqrt(1.0 - R[0, 0] - R[1, 1] + R[2, 2])
        q = [(R[1, 0] - R[0, 1]) / (4 * z), (R[0, 2] + R[2, 0]) / (4 * z), (R[1, 2] + R[2, 1]) / (4 * z), z]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


# ---------------------------------------------------------------------------------------------
# Reading


def _data_lines(path):
    """The lines of a COLMAP text file, with comments dropped but empty lines kept (images.txt's
    keypoint line may be empty)."""
    with open(path, "r", encoding="utf-8") as f:
        return [line.rstrip("\r\n") for line in f]


def read_cameras_text(path):
    cameras = {}
    for number, line in enumerate(_data_lines(path), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        items = line.split()
        try:
            model = items[1]
            if model not in MODEL_IDS:
                raise ValueError("unknown camera model " + model)
            expected = CAMERA_MODELS[MODEL_IDS[model]][1]
            params = [float(v) for v in items[4:]]
            if len(params) != expected:
                raise ValueError("%s needs %d parameters, found %d" % (model, expected, len(params)))
            camera = Camera(int(items[0]), model, int(items[2]), int(items[3]), params)
        except (IndexError, ValueError) as error:
            raise ModelError("%s:%d: %s" % (path, number, error))
        cameras[camera.camera_id] = camera
    return cameras


def read_images_text(path):
    images = {}
    lines = _data_lines(path)
    i = 0
    while i < len(lines):
        line = lines[i].strip()
        i += 1
        if not line or line.startswith("#"):
            continue
        items = line.split()
        try:
            image = Image(int(items[0]), [float(v) for v in items[1:5]], [float(v) for v in items[5:8]],
                          int(items[8]), items[9])
        except (IndexError, ValueError) as error:
            raise ModelError("%s:%d: %s" % (path, i, error))
        images[image.image_id] = image
        i += 1  # the keypoint line that follows every image line, empty or not (as COLMAP reads it)
    return images


def count_points3D_text(path):
    count = 0
    for line in _data_lines(path):
        line = line.strip()
        if line and not line.startswith("#"):
            count += 1
    return count


class _Reader:
    def __init__(self, path):
        self.path = path
        with open(path, "rb") as f:
            self.data = f.read()
        self.offset = 0

    def take(self, fmt):
        size = struct.calcsize(fmt)
        if self.offset + size > len(self.data):
            raise ModelError("%s: truncated at byte %d" % (self.path, self.offset))
        values = struct.unpack_from(fmt, self.data, self.offset)
        self.offset += size
        return values

    def skip(self, size):
        if self.offset + size > len(self.data):
            raise ModelError("%s: truncated at byte %d" % (self.path, self.offset))
        self.offset += size

    def string(self):
        end = self.data.find(b"\0", self.offset)
        if end < 0:
            raise ModelError("%s: unterminated name at byte %d" % (self.path, self.offset))
        value = self.data[self.offset:end].decode("utf-8")
        self.offset = end + 1
        return value


def read_cameras_binary(path):
    reader = _Reader(path)
    cameras = {}
    (count,) = reader.take("<Q")
    for _ in range(count):
        camera_id, model_id, width, height = reader.take("<IiQQ")
        if model_id not in CAMERA_MODELS:
            raise ModelError("%s: camera %d has unknown model id %d" % (path, camera_id, model_id))
        name, num_params = CAMERA_MODELS[model_id]
        params = reader.take("<%dd" % num_params)
        cameras[camera_id] = Camera(camera_id, name, width, height, params)
    return cameras


def read_images_binary(path):
    reader = _Reader(path)
    images = {}
    (count,) = reader.take("<Q")
    for _ in range(count):
        values = reader.take("<I7dI")
        name = reader.string()
        (num_points2D,) = reader.take("<Q")
        reader.skip(24 * num_points2D)  # x, y (double), POINT3D_ID (int64)
        images[values[0]] = Image(values[0], values[1:5], values[5:8], values[8], name)
    return images


def count_points3D_binary(path):
    reader = _Reader(path)
    (count,) = reader.take("<Q")
    return int(count)


def read_model(path):
    """A COLMAP model directory, text or binary (text when both are present, as COLMAP does not
    decide either; plucker and COLMAP write one of the two)."""
    def exists(name):
        return os.path.isfile(os.path.join(path, name))

    if exists("cameras.txt") and exists("images.txt"):
        cameras = read_cameras_text(os.path.join(path, "cameras.txt"))
        images = read_images_text(os.path.join(path, "images.txt"))
        points = os.path.join(path, "points3D.txt")
        num_points = count_points3D_text(points) if os.path.isfile(points) else 0
    elif exists("cameras.bin") and exists("images.bin"):
        cameras = read_cameras_binary(os.path.join(path, "cameras.bin"))
        images = read_images_binary(os.path.join(path, "images.bin"))
        points = os.path.join(path, "points3D.bin")
        num_points = count_points3D_binary(points) if os.path.isfile(points) else 0
    else:
        raise ModelError("%s: no COLMAP model (cameras and images, .txt or .bin)" % path)
    for image in images.values():
        if image.camera_id not in cameras:
            raise ModelError("%s: image %s names camera %d, which is not in the model"
                             % (path, image.name, image.camera_id))
    return Model(cameras, images, num_points, path)


# ---------------------------------------------------------------------------------------------
# Writing (text), for reference models: cameras and poses, no keypoints, no points


def write_model_text(path, cameras, images):
    """cameras: list of Camera; images: list of Image. Writes cameras.txt, images.txt (an empty
    keypoint line per image) and an empty points3D.txt."""
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, "cameras.txt"), "w", encoding="utf-8") as f:
        f.write("# Camera list with one line of data per camera:\n")
        f.write("#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n")
        f.write("# Number of cameras: %d\n" % len(cameras))
        for camera in cameras:
            f.write("%d %s %d %d %s\n" % (camera.camera_id, camera.model, camera.width, camera.height,
                                          " ".join(repr(float(v)) for v in camera.params)))
    with open(os.path.join(path, "images.txt"), "w", encoding="utf-8") as f:
        f.write("# Image list with two lines of data per image:\n")
        f.write("#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n")
        f.write("#   POINTS2D[] as (X, Y, POINT3D_ID)\n")
        f.write("# Number of images: %d, mean observations per image: 0\n" % len(images))
        for image in images:
            values = list(image.qvec) + list(image.tvec)
            f.write("%d %s %d %s\n\n" % (image.image_id, " ".join(repr(float(v)) for v in values),
                                         image.camera_id, image.name))
    with open(os.path.join(path, "points3D.txt"), "w", encoding="utf-8") as f:
        f.write("# 3D point list with one line of data per point:\n")
        f.write("#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n")
        f.write("# Number of points: 0, mean track length: 0\n")
