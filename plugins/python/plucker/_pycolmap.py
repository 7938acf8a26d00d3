"""Conversion between plucker.Reconstruction and pycolmap.Reconstruction (pycolmap 4.x).

pycolmap is optional: it is imported only when one of these functions is called.

pycolmap 4 models have rigs and frames; plucker's model (like COLMAP 3.8's files) has one pose per
image. to_pycolmap gives every camera a trivial rig and every image a trivial frame whose
rig_from_world is the image's cam_from_world — exactly what COLMAP 4 builds when it reads a model
without rigs.* / frames.*. from_pycolmap takes each registered image's cam_from_world (composed by
pycolmap from its rig and frame), so models with real rigs come across with the right poses.
Unregistered images are not carried over (plucker's files hold registered images only, as COLMAP's do).

pycolmap has no lines: to_pycolmap drops segments2D and lines3D, and from_pycolmap(rec, lines=model)
takes them back from a plucker model of the same images. So from_pycolmap(to_pycolmap(m), lines=m) == m
(and from_pycolmap(to_pycolmap(m)) == m for a model without lines).
"""

from __future__ import annotations

import numpy as np

from . import _ext


def _pycolmap():
    try:
        import pycolmap  # noqa: PLC0415 (optional dependency)
    except ImportError as error:  # pragma: no cover - exercised only without pycolmap
        raise ImportError("plucker.to_pycolmap / from_pycolmap need pycolmap 4.x (pip install pycolmap)") from error
    major = int(pycolmap.__version__.split(".")[0])
    if major < 4:
        raise ImportError(f"plucker.to_pycolmap / from_pycolmap need pycolmap 4.x, found {pycolmap.__version__}")
    return pycolmap


def _quaternion_xyzw(rotation_wxyz):
    w, x, y, z = rotation_wxyz
    return np.array([x, y, z, w], dtype=np.float64)


def to_pycolmap(model: _ext.Reconstruction):
    """The COLMAP part of `model` (cameras, images with keypoints, points3D) as a pycolmap.Reconstruction.

    Every camera gets a trivial rig (the camera as its reference sensor, same id) and every image a
    trivial frame (same id as the image) posed at the image's cam_from_world. Segments and 3D lines are
    not carried (pycolmap has no lines). The model is validated first (ModelError if it is invalid).
    """
    pycolmap = _pycolmap()
    model.validate()
    rec = pycolmap.Reconstruction()
    for camera_id, camera in model.cameras.items():
        rec.add_camera_with_trivial_rig(
            pycolmap.Camera(
                model=camera.model,
                width=camera.width,
                height=camera.height,
                params=camera.params,
                camera_id=camera_id,
            )
        )
    for image_id, image in model.images.items():
        pose = image.cam_from_world
        cam_from_world = pycolmap.Rigid3d(
            pycolmap.Rotation3d(_quaternion_xyzw(pose.rotation)), np.array(pose.translation, dtype=np.float64)
        )
        points2D = [pycolmap.Point2D(np.array(p.xy, dtype=np.float64)) for p in image.points2D]
        py_image = pycolmap.Image(name=image.name, points2D=points2D, camera_id=image.camera_id, image_id=image_id)
        rec.add_image_with_trivial_frame(py_image, cam_from_world)
    for point3D_id, point in model.points3D.items():
        py_point = pycolmap.Point3D()
        py_point.xyz = np.array(point.xyz, dtype=np.float64)
        py_point.color = np.array(point.rgb, dtype=np.uint8)
        py_point.error = point.error
        for element in point.track:
            py_point.track.add_element(element.image_id, element.point2D_idx)
        rec.add_point3D_with_id(point3D_id, py_point)
    return rec


def from_pycolmap(rec, lines: _ext.Reconstruction | None = None) -> _ext.Reconstruction:
    """A plucker.Reconstruction from a pycolmap.Reconstruction (pycolmap 4.x).

    Cameras, registered images (cam_from_world as pycolmap composes it from rig and frame, keypoints
    with their 3D point ids) and points3D (xyz, colour, error, track) are copied exactly. `lines`: an
    optional plucker model whose segments2D and lines3D are copied too (they must refer to images and
    segments of this model: the result is validated, ModelError otherwise).
    """
    _pycolmap()
    model = _ext.Reconstruction()
    known_models = set(_ext.camera_model_names())
    for camera_id, py_camera in rec.cameras.items():
        name = py_camera.model.name
        if name not in known_models:
            raise _ext.ModelError(f"camera {camera_id}: model {name} is not one of COLMAP 3.8's ({', '.join(sorted(known_models))})")
        model.cameras[camera_id] = _ext.Camera(
            camera_id, name, int(py_camera.width), int(py_camera.height), np.asarray(py_camera.params)
        )
    for image_id in sorted(rec.reg_image_ids()):
        py_image = rec.image(image_id)
        pose = py_image.cam_from_world()
        x, y, z, w = np.asarray(pose.rotation.quat)
        image = _ext.Image(
            image_id,
            py_image.name,
            py_image.camera_id,
            _ext.Rigid3d([w, x, y, z], np.asarray(pose.translation)),
        )
        invalid = _ext.INVALID_POINT3D_ID
        for p in py_image.points2D:
            image.points2D.append(_ext.Point2D(np.asarray(p.xy), p.point3D_id if p.has_point3D() else invalid))
        model.images[image_id] = image
    for point3D_id, py_point in rec.points3D.items():
        point = _ext.Point3D()
        point.point3D_id = point3D_id
        point.xyz = np.asarray(py_point.xyz)
        point.rgb = np.asarray(py_point.color, dtype=np.uint8)
        point.error = float(py_point.error)
        for element in py_point.track.elements:
            point.track.append(_ext.TrackElement(element.image_id, element.point2D_idx))
        model.points3D[point3D_id] = point
    if lines is not None:
        for key, segment in lines.segments2D.items():
            model.segments2D[key] = segment
        for line3D_id, line in lines.lines3D.items():
            model.lines3D[line3D_id] = line
    model.validate()
    return model
