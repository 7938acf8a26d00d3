"""See a model: cameras, points and lines in rerun (https://rerun.io), the SfM community's viewer.

    python -m plucker.view MODEL [--images DIR] [--compare MODEL2] [--output FILE.rrd | --spawn]
    plucker.view.log_model(model, images=..., color="track-length" | "error", stage=...)
    plucker.map_lines(model, images, on_stage=plucker.view.StageRecorder(images=images))

Needs rerun-sdk (`pip install .[viz]`, or `pip install rerun-sdk`); rerun is imported only when
something is logged, so `import plucker` and `python -m plucker.view --help` work without it.

The layout follows rerun's own COLMAP example (examples/python/structure_from_motion), so a COLMAP
user finds things where they expect them; what a plucker model adds (lines) sits beside it:

    /                              ViewCoordinates RIGHT_HAND_Y_DOWN (COLMAP's world, as the example)
    description                    a TextDocument: counts and the colour scales
    points                         Points3D, coloured by reprojection error (grey: not computed)
    lines                          LineStrips3D, one strip p1→p2 per 3D line, coloured by track length
                                   or by error
    camera/<image name>            Transform3D cam_from_world (ChildFromParent), ViewCoordinates RDF
    camera/<name>/image            Pinhole (the camera's K) and, with images=, the image itself
    camera/<name>/image/keypoints  Points2D: the keypoints that observe a 3D point
    camera/<name>/image/segments   LineStrips2D: the image's 2D segments, in their 3D line's colour
                                   (grey: in no triangulated line), as plucker's overlays draw them
    camera/<name>/image/lines      LineStrips2D: the 3D lines this image observes, reprojected through
                                   the full camera model (curved where the model distorts), magenta

The example logs one "camera" over a "frame" timeline; a model has every camera at once, so each
image is a child of "camera", named after the image (escaped with rerun's escape_entity_path_part).
Every entity carries its ids (AnyValues: point3D_id, line3D_id, segment_id, errors, track lengths), so
a click in the viewer names the element. With --compare the second model is logged the same way under
"compare/", whose Transform3D is the similarity `plucker evaluate` aligns it with (align_models), and
"links" joins the midpoints of lines that have the same LINE3D_ID in both.

Conventions: pixels as COLMAP's and rerun's (origin at the upper-left corner, first pixel centre at
(0.5, 0.5)), so 2D segments and images line up without offsets. A Pinhole is only the pinhole part of
a distorted camera (K): the frustum is approximate, the reprojections are not.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import pathlib
import shutil
import sys

import numpy as np

from . import _ext
from ._colormap import MISSING, scale_colors
from ._netpbm import SUFFIXES as NETPBM_SUFFIXES, read_netpbm

INSTALL_HINT = "pip install .[viz] (from plucker's source tree) or pip install rerun-sdk"
COLORS = ("track-length", "error")
# The pipeline's stages in order: log_model(stage=...) logs at this index of the "stage" timeline, so
# the viewer's time slider steps through them (detected → matched → triangulated → refined).
STAGES = ("detected", "matched", "triangulated", "refined")

REPROJECTION_COLOR = (255, 0, 255)
LINK_COLOR = (200, 200, 200)
# Models without distortion project a 3D segment to a straight one; the others are sampled.
UNDISTORTED_MODELS = ("SIMPLE_PINHOLE", "PINHOLE")
DISTORTED_SAMPLES = 16


def import_rerun():
    """rerun, or ImportError saying how to install it (the viewer's only optional dependency)."""
    try:
        import rerun
    except ImportError as error:
        raise ImportError(f"plucker.view needs rerun-sdk, which is not installed: {INSTALL_HINT}") from error
    return rerun


@dataclasses.dataclass
class ColorRanges:
    """The values at the two ends of the colour scales. One for both models of a comparison, so that
    the same colour means the same error in both."""

    point_error: tuple = (0.0, 1.0)
    lines: tuple = (0.0, 1.0)


@dataclasses.dataclass
class ModelView:
    """What log_model logged (the viewer shows exactly this)."""

    root: str
    cameras: int = 0
    points: int = 0
    lines: int = 0
    segments: dict = dataclasses.field(default_factory=dict)  # image name → 2D segments logged
    reprojected: dict = dataclasses.field(default_factory=dict)  # image name → 3D lines reprojected
    images_shown: int = 0
    images_missing: list = dataclasses.field(default_factory=list)  # "name: why"


def _views(track) -> int:
    # A track's length in views (distinct images), as `plucker render` counts it: two segments of one
    # image (a line broken by an occluder) are one view.
    return len({element.image_id for element in track})


def _line_values(model, color: str) -> np.ndarray:
    if color == "track-length":
        return np.array([_views(line.track) for line in model.lines3D.values()], dtype=np.float64)
    return model.lines3D_error()


def _error_high(errors: np.ndarray) -> float:
    # The 95th percentile, not the maximum: one diverged element would otherwise wash the rest out.
    valid = errors[np.isfinite(errors) & (errors >= 0)]
    return float(np.percentile(valid, 95)) if valid.size else 1.0


def color_ranges(*models, color: str = "track-length") -> ColorRanges:
    """The scales' ends over all `models`: errors from 0 to their 95th percentile, track lengths from
    the shortest to the longest."""
    if color not in COLORS:
        raise ValueError(f"color: expected one of {', '.join(COLORS)}, got {color!r}")
    point_errors = np.concatenate([m.points3D_error() for m in models]) if models else np.zeros(0)
    line_values = np.concatenate([_line_values(m, color) for m in models]) if models else np.zeros(0)
    if color == "track-length":
        lines = (float(line_values.min()), float(line_values.max())) if line_values.size else (2.0, 2.0)
    else:
        lines = (0.0, _error_high(line_values))
    return ColorRanges(point_error=(0.0, _error_high(point_errors)), lines=lines)


def _entity(root: str, *parts: str) -> str:
    return "/".join(([root] if root else []) + list(parts))


def _escape(rr, part: str) -> str:
    escape = getattr(rr, "escape_entity_path_part", None)
    if escape is not None:
        return escape(part)
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in part)  # pragma: no cover (old rerun)


def image_entity(rr, root: str, image) -> str:
    """The entity path of an image's camera: <root>/camera/<escaped image name>."""
    return _entity(root, "camera", _escape(rr, image.name))


def _set_stage(rr, recording, index: int) -> None:
    if hasattr(rr, "set_time"):
        rr.set_time("stage", sequence=index, recording=recording)
    else:  # pragma: no cover (rerun < 0.23)
        rr.set_time_sequence("stage", index, recording=recording)


def _reprojected_strips(camera, image, endpoints: np.ndarray) -> tuple:
    """The (K, 2) pixel polylines of 3D segments (N, 2, 3) seen by `image`: each clipped to the part in
    front of the camera, then sampled (K = 2 for pinhole models, more for distorted ones) and projected
    through the full camera model. Returns (indices into endpoints of the segments kept, polylines)."""
    rotation = image.cam_from_world.rotation_matrix()
    translation = np.asarray(image.cam_from_world.translation)
    in_cam = endpoints @ rotation.T + translation  # (N, 2, 3)
    samples = 2 if camera.model in UNDISTORTED_MODELS else DISTORTED_SAMPLES
    t = np.linspace(0.0, 1.0, samples)[:, None]
    kept, strips = [], []
    for index, (a, b) in enumerate(in_cam):
        near = 1e-6 * max(np.linalg.norm(a), np.linalg.norm(b), 1e-12)
        if a[2] <= near and b[2] <= near:
            continue  # wholly behind the camera
        if a[2] < near or b[2] < near:  # cut at z = near, keeping the part in front
            s = (near - a[2]) / (b[2] - a[2])
            cut = a + s * (b - a)
            a, b = (cut, b) if a[2] < near else (a, cut)
        kept.append(index)
        strips.append(camera.img_from_cam(a + t * (b - a)))
    return kept, strips


def _original_from_model(model_from_original) -> np.ndarray:
    """The 3×3 homography taking model pixels to the original image's, from image_maps.txt's 2×3 map."""
    forward = np.vstack([np.asarray(model_from_original, dtype=np.float64), [0.0, 0.0, 1.0]])
    return np.linalg.inv(forward)


def _to_pixels(homography, points) -> np.ndarray:
    """Points (..., 2) under a 3×3 affine map (the last row is 0 0 1: no division needed)."""
    points = np.asarray(points, dtype=np.float64)
    if homography is None:
        return points
    return points @ homography[:2, :2].T + homography[:2, 2]


def _image_pixels(rr, path: pathlib.Path):
    """An archetype for the image file, or a string saying why there is none."""
    suffix = path.suffix.lower()
    if not path.is_file():
        return "not found"
    if suffix in (".png", ".jpg", ".jpeg"):
        return rr.EncodedImage(path=path)
    if suffix in NETPBM_SUFFIXES:
        try:
            return rr.Image(read_netpbm(path))
        except ValueError as error:
            return str(error)
    return f"format {suffix or '(none)'} is not shown (PNG, JPEG, PGM and PPM are)"


def log_model(
    model,
    *,
    recording=None,
    root: str = "",
    images=None,
    color: str = "track-length",
    image_maps=None,
    stage: str | None = None,
    reference_from_model=None,
    ranges: ColorRanges | None = None,
) -> ModelView:
    """Logs `model` (a plucker.Reconstruction) to rerun in the layout of this module's docstring.

    recording: a rerun.RecordingStream (default: rerun's global recording, e.g. after rerun.init(...)).
    root: "" for the layout at the top (as rerun's COLMAP example), or a prefix such as "compare".
    images: a folder holding the model's images by image name (PNG, JPEG, PGM/PPM), drawn in each
        camera's view; images it does not have are listed in the result's images_missing.
    image_maps: with images, {image_id: (2, 3) model_from_original} (read_image_maps(model_dir), what
        import-vgg writes): those views are drawn in the original image's pixels (the 2D overlays
        mapped there, the Pinhole's matrix A⁻¹·K), so the image and the model's pixels line up.
    color: how 3D lines are coloured, "track-length" (views: distinct images of the track) or "error" (pixels).
    stage: one of STAGES: log on the "stage" timeline at that stage's index instead of statically, so
        that several calls (detected, ..., refined) are stepped through with the time slider.
    reference_from_model: a (4, 4) similarity X_ref = s·R·X + t (align_models(...).reference_from_estimate),
        logged as the Transform3D of `root` (which must then not be ""), so the model's own coordinates
        stay in the recording and the viewer shows them in the reference's frame.
    ranges: the colour scales' ends (default: color_ranges(model, color=color)).
    Returns a ModelView with the counts logged. ImportError naming `pip install .[viz]` without rerun.
    """
    rr = import_rerun()
    if color not in COLORS:
        raise ValueError(f"color: expected one of {', '.join(COLORS)}, got {color!r}")
    if stage is not None and stage not in STAGES:
        raise ValueError(f"stage: expected one of {', '.join(STAGES)}, got {stage!r}")
    if reference_from_model is not None and not root:
        raise ValueError("reference_from_model needs a root entity (e.g. root='compare') to carry the transform")
    model.validate()  # a ModelError naming the element, before anything is logged
    ranges = ranges or color_ranges(model, color=color)
    static = stage is None
    if not static:
        _set_stage(rr, recording, STAGES.index(stage))

    def log(path, *archetypes):
        rr.log(path, *archetypes, static=static, recording=recording)

    def clear(path):
        # Nothing of this kind at this stage: on the timeline, clear what an earlier stage logged there
        # (rerun shows an entity's latest value); statically there is nothing to clear.
        if not static:
            rr.log(path, rr.Clear(recursive=False), recording=recording)

    view = ModelView(root=root)
    if not root:
        rr.log("/", rr.ViewCoordinates.RIGHT_HAND_Y_DOWN, static=True, recording=recording)
    if reference_from_model is not None:
        similarity = np.asarray(reference_from_model, dtype=np.float64)
        if similarity.shape != (4, 4):
            raise ValueError(f"reference_from_model: expected shape (4, 4), got {similarity.shape}")
        log(root, rr.Transform3D(translation=similarity[:3, 3], mat3x3=similarity[:3, :3]))

    # Points, coloured by reprojection error (COLMAP's ERROR column; −1 = not computed, grey).
    point_ids = model.point3D_ids()
    point_errors = model.points3D_error()
    point_colors = scale_colors(point_errors, *ranges.point_error)
    point_colors[point_errors < 0] = MISSING
    track_lengths = np.array([len(p.track) for p in model.points3D.values()], dtype=np.int64)
    if len(point_ids):
        log(
            _entity(root, "points"),
            rr.Points3D(model.points3D_xyz(), colors=point_colors),
            rr.AnyValues(point3D_id=point_ids, error=point_errors, track_length=track_lengths),
        )
    else:
        clear(_entity(root, "points"))
    view.points = len(point_ids)

    # Lines: one strip p1 → p2 each, in the chosen colour; the same colour marks their 2D segments.
    line_ids = model.line3D_ids()
    endpoints = model.lines3D_endpoints()
    line_colors = scale_colors(_line_values(model, color), *ranges.lines)
    if len(line_ids):
        log(
            _entity(root, "lines"),
            rr.LineStrips3D(endpoints, colors=line_colors),
            rr.AnyValues(
                line3D_id=line_ids,
                error=model.lines3D_error(),
                track_length=np.array([_views(line.track) for line in model.lines3D.values()], dtype=np.int64),
            ),
        )
    else:
        clear(_entity(root, "lines"))
    view.lines = len(line_ids)
    color_of_line = {int(i): c for i, c in zip(line_ids, line_colors)}
    index_of_line = {int(i): k for k, i in enumerate(line_ids)}
    lines_in_image: dict = {}
    for line_id, line in model.lines3D.items():
        for element in line.track:
            lines_in_image.setdefault(element.image_id, set()).add(index_of_line[line_id])

    segment_ids = model.segments2D_ids()  # (S, 3): image_id, segment_id, line3D_id
    segment_ends = model.segments2D_endpoints()
    images_dir = pathlib.Path(images) if images is not None else None
    for image_id, image in model.images.items():
        camera = model.cameras[image.camera_id]
        entity = image_entity(rr, root, image)
        w, x, y, z = image.cam_from_world.rotation
        log(
            entity,
            rr.Transform3D(
                translation=image.cam_from_world.translation,
                rotation=rr.Quaternion(xyzw=[x, y, z, w]),
                relation=rr.TransformRelation.ChildFromParent,  # COLMAP's pose is camera from world
            ),
            rr.ViewCoordinates.RDF,  # COLMAP's camera: x right, y down, z forward
            rr.AnyValues(image_id=[image_id], image_name=[image.name], camera_model=[camera.model]),
        )
        # The image view's pixels: the model's, or with an image map the original image's.
        to_image = None
        if images is not None and image_maps and image_id in image_maps:
            to_image = _original_from_model(image_maps[image_id])
        image_from_camera = camera.calibration_matrix()
        if to_image is not None:
            image_from_camera = to_image @ image_from_camera
        log(
            _entity(entity, "image"),
            rr.Pinhole(image_from_camera=image_from_camera, resolution=[camera.width, camera.height]),
        )
        view.cameras += 1
        if images_dir is not None:
            pixels = _image_pixels(rr, images_dir / image.name)
            if isinstance(pixels, str):
                view.images_missing.append(f"{image.name}: {pixels}")
            else:
                log(_entity(entity, "image"), pixels)
                view.images_shown += 1

        # Keypoints of a point the model has (not INVALID_POINT3D_ID, not a point since removed), in
        # the example's colour.
        keypoint_ids = image.point3D_ids
        observed = np.isin(keypoint_ids, point_ids)
        if observed.any():
            log(
                _entity(entity, "image", "keypoints"),
                rr.Points2D(_to_pixels(to_image, image.points2D_xy[observed]), colors=[[34, 138, 167]]),
                rr.AnyValues(point3D_id=keypoint_ids[observed]),
            )
        else:
            clear(_entity(entity, "image", "keypoints"))

        mine = segment_ids[:, 0] == image_id if len(segment_ids) else np.zeros(0, dtype=bool)
        if mine.any():
            colors = np.array(
                [color_of_line.get(int(line_id), MISSING) for line_id in segment_ids[mine, 2]], dtype=np.uint8
            )
            log(
                _entity(entity, "image", "segments"),
                rr.LineStrips2D(_to_pixels(to_image, segment_ends[mine]), colors=colors),
                rr.AnyValues(segment_id=segment_ids[mine, 1], line3D_id=segment_ids[mine, 2]),
            )
        else:
            clear(_entity(entity, "image", "segments"))
        view.segments[image.name] = int(mine.sum())

        seen = sorted(lines_in_image.get(image_id, ()))
        kept, strips = _reprojected_strips(camera, image, endpoints[seen]) if seen else ([], [])
        if strips:
            log(
                _entity(entity, "image", "lines"),
                rr.LineStrips2D(
                    [_to_pixels(to_image, strip) for strip in strips], colors=[REPROJECTION_COLOR], radii=[-0.75]
                ),
                rr.AnyValues(line3D_id=line_ids[np.asarray(seen)[kept]]),
            )
        else:
            clear(_entity(entity, "image", "lines"))
        view.reprojected[image.name] = len(strips)

    description = _describe(model, view, color, ranges, stage)
    log(_entity(root, "description"), rr.TextDocument(description, media_type="text/markdown"))
    if not static and hasattr(rr, "reset_time"):
        rr.reset_time(recording=recording)
    return view


class StageRecorder:
    """The on_stage hook of plucker's steps: logs the model as each stage left it on the "stage"
    timeline (log_model(model, stage=...)), so the viewer's slider steps through the pipeline:

        import rerun as rr, plucker, plucker.view
        rr.init("house"); rr.save("house.rrd")                  # or rr.spawn()
        stages = plucker.view.StageRecorder(images="images/")
        plucker.map_lines(model, "images/", on_stage=stages)     # detected → matched → triangulated → refined

    or step by step, the same recorder given to each (detect_lines: "detected", match_lines: "matched",
    triangulate: "triangulated", refine: "refined"). The keywords are log_model's (recording, root,
    images, image_maps, color); `views` maps each stage logged to its ModelView. Each stage has its own
    colour scales (a stage without lines has none). rerun is imported when the recorder is made, so a
    missing rerun-sdk is said before the step runs."""

    def __init__(self, *, recording=None, root: str = "", images=None, image_maps=None, color: str = "track-length"):
        import_rerun()
        if color not in COLORS:
            raise ValueError(f"color: expected one of {', '.join(COLORS)}, got {color!r}")
        self.options = dict(recording=recording, root=root, images=images, image_maps=image_maps, color=color)
        self.views = {}

    def __call__(self, stage: str, model) -> None:
        self.views[stage] = log_model(model, stage=stage, **self.options)


def _describe(model, view: ModelView, color: str, ranges: ColorRanges, stage) -> str:
    low, high = ranges.lines
    text = [
        f"# plucker model{f' ({stage})' if stage else ''}",
        f"{view.cameras} cameras, {view.points} points, {view.lines} 3D lines, {len(model.segments2D)} 2D segments.",
        "",
        f"* points: reprojection error, dark {ranges.point_error[0]:.3g} px → yellow {ranges.point_error[1]:.3g} px "
        "(grey: not computed)",
        f"* lines: {color}, dark {low:.3g} → yellow {high:.3g}{' px' if color == 'error' else ''}",
        "* in each image: segments in their 3D line's colour (grey: none), reprojected 3D lines in magenta",
    ]
    if view.images_missing:
        text.append(f"* images not shown: {len(view.images_missing)} ({view.images_missing[0]}, ...)")
    return "\n".join(text)


def log_links(reference, estimate, reference_from_estimate, *, recording=None, path: str = "links") -> int:
    """Thin strips between the midpoints of lines with the same LINE3D_ID in both models, the estimate's
    brought into the reference's frame by the (4, 4) similarity. Returns how many were logged."""
    rr = import_rerun()
    similarity = np.asarray(reference_from_estimate, dtype=np.float64)
    shared = sorted(set(reference.lines3D.keys()) & set(estimate.lines3D.keys()))
    if not shared:
        return 0
    ref_mid = np.array([(reference.lines3D[i].p1 + reference.lines3D[i].p2) / 2 for i in shared])
    est_mid = np.array([(estimate.lines3D[i].p1 + estimate.lines3D[i].p2) / 2 for i in shared])
    est_mid = est_mid @ similarity[:3, :3].T + similarity[:3, 3]
    rr.log(
        path,
        rr.LineStrips3D(np.stack([ref_mid, est_mid], axis=1), colors=[LINK_COLOR], radii=[-0.5]),
        rr.AnyValues(line3D_id=np.array(shared, dtype=np.uint64)),
        static=True,
        recording=recording,
    )
    return len(shared)


def log_comparison(
    model, other, *, recording=None, align: str = "cameras", images=None, image_maps=None, color: str = "track-length"
):
    """`model` at the top and `other` under "compare", aligned to it as `plucker evaluate --align`
    aligns an estimate to its reference (align_models), one colour scale for both, matched lines linked.
    Returns (ModelAlignment, ModelView of model, ModelView of other, links logged)."""
    alignment = _ext.align_models(model, other, method=align)
    ranges = color_ranges(model, other, color=color)
    first = log_model(model, recording=recording, images=images, image_maps=image_maps, color=color, ranges=ranges)
    second = log_model(
        other,
        recording=recording,
        root="compare",
        color=color,
        ranges=ranges,
        reference_from_model=alignment.reference_from_estimate,
    )
    links = log_links(model, other, alignment.reference_from_estimate, recording=recording)
    return alignment, first, second, links


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m plucker.view",
        description="Show a plucker/COLMAP model (cameras, points, 3D lines, each image's segments) in rerun. "
        f"Needs rerun-sdk: {INSTALL_HINT}.",
    )
    parser.add_argument("model", metavar="MODEL", help="model directory (cameras, images, points3D; lines2D/lines3D)")
    parser.add_argument("--images", metavar="DIR", help="the images, by image name, drawn in each camera's view")
    parser.add_argument(
        "--compare",
        metavar="MODEL2",
        help="a second model (e.g. before refinement, or an estimate), aligned to MODEL as `plucker evaluate` aligns "
        "it and shown under compare/, matched lines linked",
    )
    parser.add_argument(
        "--align",
        choices=("cameras", "points", "none"),
        default="cameras",
        help="how --compare aligns MODEL2 (evaluate's --align; default: cameras)",
    )
    parser.add_argument(
        "--color", choices=COLORS, default="track-length", help="3D line colour (default: track-length)"
    )
    sink = parser.add_mutually_exclusive_group()
    sink.add_argument("--output", metavar="FILE.rrd", help="write a recording for `rerun FILE.rrd` instead of spawning")
    sink.add_argument("--spawn", action="store_true", help="start a rerun viewer and stream to it (the default)")
    return parser


def _spawn_viewer(rr) -> None:
    # Without a display the viewer starts, fails to open its window and the data is dropped, while
    # rr.spawn returns as if all went well: refuse up front instead, so the user is told to write a file.
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise RuntimeError("no display (neither DISPLAY nor WAYLAND_DISPLAY is set)")
    # rerun-sdk installs the viewer (`rerun`) beside the interpreter; a venv used without activating it
    # does not have that folder on PATH, where rr.spawn looks.
    beside = pathlib.Path(sys.executable).parent
    if shutil.which("rerun") is None and (beside / "rerun").is_file():
        os.environ["PATH"] = f"{beside}{os.pathsep}{os.environ.get('PATH', '')}"
    rr.spawn()


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    try:
        rr = import_rerun()
    except ImportError as error:
        print(f"plucker.view: {error}", file=sys.stderr)
        return 1
    try:  # everything that can fail on the input, before a viewer is started or a file begun
        model = _ext.Reconstruction.read(args.model)
        model.validate()
        other = _ext.Reconstruction.read(args.compare) if args.compare else None
        if other is not None:
            other.validate()
        # With images, the model's image_maps.txt ({} without one) puts them in the model's pixels.
        image_maps = _ext.read_image_maps(args.model, model) if args.images else None
    except _ext.ModelError as error:
        print(f"plucker.view: {error}", file=sys.stderr)
        return 1
    # The global recording (rerun.init), as rerun's examples do: a free-standing RecordingStream cannot
    # be saved before rerun 0.23 ("Rerun is disabled - save() call ignored").
    rr.init("plucker")
    if args.output:
        rr.save(args.output)
    else:
        try:
            _spawn_viewer(rr)
        except RuntimeError as error:
            print(f"plucker.view: could not start the rerun viewer: {error}", file=sys.stderr)
            print("plucker.view: write a file instead (--output model.rrd) and open it with rerun", file=sys.stderr)
            return 1
    if other is None:
        views = [log_model(model, images=args.images, image_maps=image_maps, color=args.color)]
        summary = ""
    else:
        alignment, *views, links = log_comparison(
            model, other, align=args.align, images=args.images, image_maps=image_maps, color=args.color
        )
        if alignment.applied:
            summary = (
                f"; compare: aligned by {alignment.method} ({alignment.correspondences} correspondences, "
                f"rms {alignment.rms:.3g}), {links} matched lines linked"
            )
        else:
            reason = alignment.not_applied or "no alignment asked for"
            summary = f"; compare: not aligned ({reason}), {links} matched lines linked"
    rr.disconnect()  # flushes: the file is complete when main returns
    first = views[0]
    for missing in first.images_missing:
        print(f"plucker.view: image {missing}", file=sys.stderr)
    target = args.output or "the rerun viewer"
    print(
        f"{target}: {first.cameras} cameras, {first.points} points, {first.lines} lines, "
        f"{sum(first.segments.values())} segments{summary}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
