"""Distorted COLMAP cameras replaced by their pinhole part, with every observation undistorted.

For a peer that projects through pinhole cameras only (LIMAP 2.0's line residuals): the image
coordinates of every point and segment endpoint are moved to where a pinhole camera with the same focal
length and principal point sees the same ray, as COLMAP's image_undistorter does to whole images.
Needs numpy and pycolmap 4 (tested by tests/python/test_bench_pinhole_undistortion.py).
"""
import numpy as np


def undistort_to_pinhole(reconstruction, segments):
    """Every distorted camera replaced by its pinhole part (SIMPLE_PINHOLE for one focal length, else
    PINHOLE), its images' points and segment endpoints undistorted; returns how many cameras changed."""
    pinhole = {"SIMPLE_PINHOLE", "PINHOLE"}
    changed = 0
    for camera_id, camera in reconstruction.cameras.items():
        model = str(camera.model).split(".")[-1]
        if model in pinhole:
            continue
        fx, fy = camera.focal_length_x, camera.focal_length_y
        cx, cy = camera.principal_point_x, camera.principal_point_y
        focal = np.array([fx, fy])
        centre = np.array([cx, cy])
        for image in reconstruction.images.values():
            if image.camera_id != camera_id:
                continue
            if image.num_points2D() > 0:
                xy = np.array([p.xy for p in image.points2D])
                undistorted = camera.cam_from_img(xy) * focal + centre
                for point, value in zip(image.points2D, undistorted):
                    point.xy = value
            for segment_id, (x1, y1, x2, y2) in list(segments.get(image.image_id, {}).items()):
                ends = camera.cam_from_img(np.array([[x1, y1], [x2, y2]])) * focal + centre
                segments[image.image_id][segment_id] = (*ends[0], *ends[1])
        one_focal = model in {"SIMPLE_RADIAL", "RADIAL", "SIMPLE_RADIAL_FISHEYE", "RADIAL_FISHEYE"}
        reconstruction.cameras[camera_id].model = "SIMPLE_PINHOLE" if one_focal else "PINHOLE"
        reconstruction.cameras[camera_id].params = [fx, cx, cy] if one_focal else [fx, fy, cx, cy]
        changed += 1
    return changed
