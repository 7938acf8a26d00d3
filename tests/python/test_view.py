"""plucker.view: the rerun recording of a model, read back with rerun's own reader and checked against
the model (entity paths, counts, and the geometry: the recorded cameras, points and lines reproduce
the model's reprojection errors); align_models against a known similarity; the command line with and
without rerun-sdk. Tests that need rerun skip where rerun-sdk is not installed (it is the optional
extra `viz`)."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import plucker
from plucker._netpbm import read_netpbm

SOURCE_DIR = pathlib.Path(os.environ.get("PLUCKER_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED = pathlib.Path(os.environ.get("PLUCKER_SHARED_DIR", SOURCE_DIR.parent / "shared"))
HOUSE = SHARED / "data" / "vgg" / "model_house"

# Runs plucker.view's command line in a fresh interpreter in which `import rerun` fails, as it does
# where rerun-sdk is not installed (sys.modules[name] = None makes the import raise ImportError).
WITHOUT_RERUN = (
    "import runpy, sys; sys.modules['rerun'] = None; sys.argv = ['plucker.view'] + sys.argv[1:]; "
    "runpy.run_module('plucker.view', run_name='__main__')"
)


def run_python(*args, cwd=None):
    return subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, cwd=cwd)


# ---------------------------------------------------------------------------------------------------
# Reading a recording back, with rerun's API: rerun.chunk.RrdReader (rerun-sdk 0.4x) or
# rerun.dataframe (0.19 to 0.3x). Both give one column per component, named "Archetype:field" for
# archetypes and by their own name for AnyValues.


class Recording:
    def __init__(self, static, timed):
        self.static = static  # {entity path: {component: value}}
        self.timed = timed  # {entity path: [({timeline: value}, {component: value})]}

    def entities(self, prefix="/"):
        return sorted(path for path in self.static if path.startswith(prefix))

    def get(self, entity, component):
        assert entity in self.static, f"{entity} is not in the recording (has: {self.entities()[:8]} ...)"
        assert component in self.static[entity], f"{entity} has no {component}: {sorted(self.static[entity])}"
        return self.static[entity][component]


def _read_with_chunks(path, RrdReader):
    static, timed = {}, {}
    for chunk in RrdReader(str(path)).stream():
        batch = chunk.to_record_batch()
        timelines = set(chunk.timeline_names)
        names = [n for n in batch.schema.names if n not in timelines and not n.startswith("rerun.controls")]
        for row in range(batch.num_rows):
            cells = {n: batch.column(n)[row].as_py() for n in names if batch.column(n)[row].is_valid}
            if chunk.is_static:
                static.setdefault(chunk.entity_path, {}).update(cells)
            else:
                # The timelines plucker.view sets ("stage"), not rerun's own clock (log_time, log_tick).
                times = {t: batch.column(t)[row].as_py() for t in timelines if t not in ("log_time", "log_tick")}
                timed.setdefault(chunk.entity_path, []).append((times, cells))
    return Recording(static, timed)


def _read_with_dataframe(path, dataframe):
    recording = dataframe.load_recording(str(path))
    schema = recording.schema()

    def rows(index):
        import pyarrow  # rerun's own dependency

        table = recording.view(index=index, contents="/**").select().read_all()
        # rerun's clock (log_time, nanoseconds) does not convert to Python; the tests do not need it.
        clock = [n for n in table.column_names if pyarrow.types.is_timestamp(table.schema.field(n).type)]
        yield from table.drop_columns(clock).to_pylist()

    static = {}
    # A column is named "<entity path>:<component>" in the tables the views read.
    columns = [(c.entity_path, c.component, f"{c.entity_path}:{c.component}") for c in schema.component_columns()]
    static_columns = {f"{c.entity_path}:{c.component}" for c in schema.component_columns() if c.is_static}
    for row in rows(None):
        for entity, component, name in columns:
            if name in static_columns and row.get(name) is not None:
                static.setdefault(entity, {})[component] = row[name]
    timed = {}
    for index in schema.index_columns():
        if index.name in ("log_time", "log_tick"):
            continue
        for row in rows(index.name):
            cells = {}  # entity → its components in this row
            for entity, component, name in columns:
                if name not in static_columns and row.get(name) is not None:
                    cells.setdefault(entity, {})[component] = row[name]
            for entity, values in cells.items():
                timed.setdefault(entity, []).append(({index.name: row[index.name]}, values))
    return Recording(static, timed)


def read_recording(path):
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    try:
        from rerun.chunk import RrdReader
    except ImportError:
        RrdReader = None
    if RrdReader is not None:
        return _read_with_chunks(path, RrdReader)
    try:
        import rerun.dataframe as dataframe
    except ImportError:
        pytest.skip(
            f"rerun-sdk {rr.__version__} cannot read a recording back (neither rerun.chunk nor rerun.dataframe)"
        )
    return _read_with_dataframe(path, dataframe)


def write_recording(path, log):
    """Calls log() with rerun's global recording saving to `path`; returns the recording read back."""
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    rr.init("plucker_test")
    rr.save(str(path))
    result = log()
    rr.disconnect()
    return result, read_recording(path)


# ---------------------------------------------------------------------------------------------------
# Independent geometry: the recorded values turned back into projections here, not by plucker.view.


def rgb(packed):
    """rerun's packed 0xRRGGBBAA → (r, g, b)."""
    return ((packed >> 24) & 255, (packed >> 16) & 255, (packed >> 8) & 255)


def rotation_from_xyzw(q):
    x, y, z, w = np.asarray(q, dtype=np.float64) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def mat3(value):
    """A recorded 3×3 (rerun stores matrices column-major)."""
    return np.asarray(value, dtype=np.float64).reshape(3, 3).T


def single(value):
    # A one-instance component reads back as a list of one (e.g. [[x, y, z]]) or the value itself.
    return value[0] if isinstance(value, list) and len(value) == 1 and isinstance(value[0], list) else value


def distance_to_line(points, a, b):
    direction = (b - a) / np.linalg.norm(b - a)
    offsets = points - a
    return np.abs(offsets[:, 0] * direction[1] - offsets[:, 1] * direction[0])


@pytest.fixture(scope="module")
def planes_triangulated(planes_input):
    """data/planes/input with its lines and points triangulated: every error is a real, non-zero one."""
    model = plucker.Reconstruction.read(planes_input)
    report = plucker.triangulate(model)
    assert report.lines_triangulated == len(model.lines3D) > 0
    return model


def image_path(rr, image):
    return "/camera/" + rr.escape_entity_path_part(image.name)


def check_layout(recording, model, rr, root="/", with_pixels=None):
    """Entity paths and counts of a recording of `model` against the model itself."""
    prefix = root if root.endswith("/") else root + "/"
    cameras = [p for p in recording.entities(prefix + "camera/") if p.count("/") == prefix.count("/") + 1]
    assert len(cameras) == len(model.images)
    points = recording.get(prefix + "points", "Points3D:positions")
    assert len(points) == len(model.points3D)
    assert sorted(recording.get(prefix + "points", "point3D_id")) == sorted(model.points3D.keys())
    strips = recording.get(prefix + "lines", "LineStrips3D:strips")
    assert len(strips) == len(model.lines3D)
    assert all(len(strip) == 2 for strip in strips)
    assert sorted(recording.get(prefix + "lines", "line3D_id")) == sorted(model.lines3D.keys())
    line_colors = dict(
        zip(recording.get(prefix + "lines", "line3D_id"), recording.get(prefix + "lines", "LineStrips3D:colors"))
    )
    for image_id, image in model.images.items():
        camera_path = prefix + "camera/" + rr.escape_entity_path_part(image.name)
        assert camera_path in cameras
        assert single(recording.get(camera_path, "image_name")) in (image.name, [image.name])
        camera = model.cameras[image.camera_id]
        resolution = single(recording.get(camera_path + "/image", "Pinhole:resolution"))
        assert resolution == [camera.width, camera.height]
        # Segments: as many as the model has in this image, with their ids, in their line's colour.
        segments = [s for s in model.segments2D.values() if s.image_id == image_id]
        if segments:
            logged = recording.get(camera_path + "/image/segments", "LineStrips2D:strips")
            assert len(logged) == len(segments)
            ids = recording.get(camera_path + "/image/segments", "segment_id")
            assert sorted(ids) == sorted(s.segment_id for s in segments)
            colors = recording.get(camera_path + "/image/segments", "LineStrips2D:colors")
            by_id = {s.segment_id: s for s in segments}
            for segment_id, color in zip(ids, colors):
                line3D_id = by_id[segment_id].line3D_id
                if line3D_id in line_colors:
                    assert color == line_colors[line3D_id]
        else:
            assert camera_path + "/image/segments" not in recording.static
        # Keypoints: those that observe a point of the model.
        keypoints = sum(1 for p in image.point3D_ids if int(p) in model.points3D)
        if keypoints:
            assert len(recording.get(camera_path + "/image/keypoints", "Points2D:positions")) == keypoints
        # Reprojected lines: those whose track has this image.
        seen = {i for i, line in model.lines3D.items() if any(e.image_id == image_id for e in line.track)}
        if seen:
            assert set(recording.get(camera_path + "/image/lines", "line3D_id")) == seen
        if with_pixels is not None:
            has_image = image.name in with_pixels
            assert (
                "Image:buffer" in recording.static[camera_path + "/image"]
                or "EncodedImage:blob" in recording.static[camera_path + "/image"]
            ) == has_image


# ---------------------------------------------------------------------------------------------------
# The recording of data/planes


def test_the_recording_holds_the_model(planes_triangulated, tmp_path):
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    import plucker.view

    view, recording = write_recording(tmp_path / "planes.rrd", lambda: plucker.view.log_model(planes_triangulated))
    assert (view.cameras, view.points, view.lines) == (8, 200, 40)
    check_layout(recording, planes_triangulated, rr)
    assert recording.get("/", "ViewCoordinates:xyz")  # COLMAP's world, as rerun's COLMAP example
    text = single(recording.get("/description", "TextDocument:text"))
    assert "40 3D lines" in str(text)


def test_the_recorded_cameras_reproduce_the_reprojection_errors(planes_triangulated, tmp_path):
    """Points: projecting the recorded points through the recorded Transform3D (a quaternion, camera from
    world) and Pinhole gives back the recorded keypoints to within each point's mean error. Lines: the
    recorded reprojections' distances to the recorded segments average to each line's ERROR."""
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    import plucker.view

    model = planes_triangulated
    _, recording = write_recording(tmp_path / "planes.rrd", lambda: plucker.view.log_model(model, color="error"))
    xyz = dict(zip(recording.get("/points", "point3D_id"), np.asarray(recording.get("/points", "Points3D:positions"))))
    point_sum = {i: 0.0 for i in model.points3D}
    line_sum = {i: 0.0 for i in model.lines3D}
    for image in model.images.values():
        path = image_path(rr, image)
        assert single(recording.get(path, "Transform3D:relation")) in (2, "ChildFromParent", [2])
        rotation = rotation_from_xyzw(single(recording.get(path, "Transform3D:quaternion")))
        translation = np.asarray(single(recording.get(path, "Transform3D:translation")))
        K = mat3(single(recording.get(path + "/image", "Pinhole:image_from_camera")))
        ids = recording.get(path + "/image/keypoints", "point3D_id")
        pixels = np.asarray(recording.get(path + "/image/keypoints", "Points2D:positions"))
        for point_id, pixel in zip(ids, pixels):
            in_cam = rotation @ xyz[point_id] + translation
            projected = (K @ in_cam)[:2] / in_cam[2]
            point_sum[point_id] += np.linalg.norm(projected - pixel)
        lines_path, segments_path = path + "/image/lines", path + "/image/segments"
        strips = dict(zip(recording.get(lines_path, "line3D_id"), recording.get(lines_path, "LineStrips2D:strips")))
        segments = zip(recording.get(segments_path, "line3D_id"), recording.get(segments_path, "LineStrips2D:strips"))
        for line_id, segment in segments:
            if line_id in strips:
                a, b = np.asarray(strips[line_id][0]), np.asarray(strips[line_id][-1])
                line_sum[line_id] += distance_to_line(np.asarray(segment), a, b).sum()
    for point_id, point in model.points3D.items():
        assert point.error > 0
        assert point_sum[point_id] / len(point.track) == pytest.approx(point.error, abs=2e-3)
    for line_id, line in model.lines3D.items():
        assert line.error > 0
        assert line_sum[line_id] / (2 * len(line.track)) == pytest.approx(line.error, abs=2e-3)


def test_line_colours_follow_the_chosen_value(planes_triangulated, tmp_path):
    pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    import plucker.view

    model = planes_triangulated
    for color, values in (
        ("track-length", {i: len({e.image_id for e in line.track}) for i, line in model.lines3D.items()}),
        ("error", {i: line.error for i, line in model.lines3D.items()}),
    ):
        _, recording = write_recording(tmp_path / f"{color}.rrd", lambda: plucker.view.log_model(model, color=color))
        colors = dict(zip(recording.get("/lines", "line3D_id"), recording.get("/lines", "LineStrips3D:colors")))
        # Viridis: the lowest value darkest (by its blue-purple end), the highest yellow.
        lowest, highest = min(values, key=values.get), max(values, key=values.get)
        low, high = rgb(colors[lowest]), rgb(colors[highest])
        assert sum(high) > sum(low) and high[0] > high[2] and low[2] > low[0]
        # Equal values, equal colours.
        by_value = {}
        for line_id, value in values.items():
            by_value.setdefault(value, set()).add(colors[line_id])
        if color == "track-length":
            assert all(len(c) == 1 for c in by_value.values())
    with pytest.raises(ValueError, match="color"):
        plucker.view.log_model(model, color="rainbow")


def test_stages_go_on_a_timeline(planes_triangulated, planes_input, tmp_path):
    pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    import plucker.view

    before = plucker.Reconstruction.read(planes_input)  # matched: tracks, no 3D lines yet

    def log():
        plucker.view.log_model(before, stage="matched")
        plucker.view.log_model(planes_triangulated, stage="triangulated")

    _, recording = write_recording(tmp_path / "stages.rrd", log)
    assert "/lines" not in recording.static  # timed, not static: the slider steps through the stages
    stages = {times["stage"] for times, cells in recording.timed["/lines"] if cells.get("LineStrips3D:strips")}
    assert stages == {plucker.view.STAGES.index("triangulated")}
    # The matched stage has no 3D lines: it clears the entity rather than leaving it out, so that
    # stepping back from "triangulated" does not keep showing lines.
    # (rerun.chunk shows the Clear itself, rerun.dataframe its effect, an empty list of strips.)
    cleared = {times["stage"] for times, cells in recording.timed["/lines"] if not cells.get("LineStrips3D:strips")}
    assert cleared == {plucker.view.STAGES.index("matched")}
    point_stages = {times["stage"] for times, _ in recording.timed["/points"]}
    assert point_stages == {plucker.view.STAGES.index("matched"), plucker.view.STAGES.index("triangulated")}
    with pytest.raises(ValueError, match="stage"):
        plucker.view.log_model(before, stage="polished")


def write_pgm(path, width, height, value):
    path.write_bytes(b"P5\n# plucker test\n%d %d\n255\n" % (width, height) + bytes([value]) * (width * height))


def test_images_are_shown_in_their_cameras(planes_triangulated, tmp_path):
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    import plucker.view

    model = planes_triangulated.copy()
    images = tmp_path / "images"
    images.mkdir()
    for image in model.images.values():
        image.name = image.name.replace(".png", ".pgm")
    names = sorted(image.name for image in model.images.values())
    for name in names[1:]:  # the first is left out: listed as missing, drawn without its image
        camera = model.cameras[next(i for i in model.images.values() if i.name == name).camera_id]
        write_pgm(images / name, camera.width, camera.height, 128)
    view, recording = write_recording(tmp_path / "images.rrd", lambda: plucker.view.log_model(model, images=images))
    assert view.images_shown == len(names) - 1
    assert view.images_missing == [f"{names[0]}: not found"]
    check_layout(recording, model, rr, with_pixels=set(names[1:]))
    for image in model.images.values():
        if image.name != names[0]:
            camera = model.cameras[image.camera_id]
            buffer = single(recording.get(image_path(rr, image) + "/image", "Image:buffer"))
            assert len(buffer) == camera.width * camera.height


def test_the_command_line_writes_a_recording(planes_triangulated, planes_reference, tmp_path):
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    planes_triangulated.write(tmp_path / "model")
    result = run_python("-m", "plucker.view", tmp_path / "model", "--output", tmp_path / "cli.rrd", "--color", "error")
    assert result.returncode == 0, result.stderr
    assert "8 cameras, 200 points, 40 lines, 319 segments" in result.stdout
    check_layout(read_recording(tmp_path / "cli.rrd"), planes_triangulated, rr)
    # --compare: the reference under compare/, aligned, the 40 lines linked.
    result = run_python(
        "-m", "plucker.view", tmp_path / "model", "--compare", planes_reference, "--output", tmp_path / "compare.rrd"
    )
    assert result.returncode == 0, result.stderr
    assert "aligned by cameras (8 correspondences" in result.stdout and "40 matched lines linked" in result.stdout
    recording = read_recording(tmp_path / "compare.rrd")
    check_layout(recording, plucker.Reconstruction.read(planes_reference), rr, root="/compare")
    assert len(recording.get("/links", "LineStrips3D:strips")) == 40
    # A model that cannot be read: exit 1, the reader's message, no recording.
    result = run_python("-m", "plucker.view", tmp_path / "nowhere", "--output", tmp_path / "bad.rrd")
    assert result.returncode == 1 and "nowhere" in result.stderr
    assert not (tmp_path / "bad.rrd").exists()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="a Linux check (DISPLAY, WAYLAND_DISPLAY)")
def test_spawning_without_a_display_says_to_write_a_file(planes_reference):
    pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    environment = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run(
        [sys.executable, "-m", "plucker.view", str(planes_reference), "--spawn"],
        capture_output=True,
        text=True,
        env=environment,
    )
    assert result.returncode == 1
    assert "no display" in result.stderr and "--output" in result.stderr


# ---------------------------------------------------------------------------------------------------
# --compare: align_models, and the comparison's recording


def moved(model, scale, rotation_xyzw, translation):
    """The model under X' = s·R·X + t: points, lines and cameras (whose images do not change)."""
    out = model.copy()
    R = rotation_from_xyzw(rotation_xyzw)
    t = np.asarray(translation, dtype=np.float64)
    for point in out.points3D.values():
        point.xyz = scale * R @ point.xyz + t
    for line in out.lines3D.values():
        line.p1 = scale * R @ line.p1 + t
        line.p2 = scale * R @ line.p2 + t
        line.line = line.line.transform(R, scale, t)
    x, y, z, w = np.asarray(rotation_xyzw) / np.linalg.norm(rotation_xyzw)
    for image in out.images.values():
        # X_cam = Rc·X + tc with X = Rᵀ(X' − t)/s; times s (the same image): Rc·Rᵀ·X' + s·tc − Rc·Rᵀ·t.
        pose = image.cam_from_world
        Rc = pose.rotation_matrix()
        qw, qx, qy, qz = pose.rotation
        # Rc·Rᵀ as a quaternion: q_c ⊗ conj(q_R).
        a = np.array([qw, qx, qy, qz])
        b = np.array([w, -x, -y, -z])
        product = np.array(
            [
                a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
            ]
        )
        image.cam_from_world = plucker.Rigid3d(product, scale * np.asarray(pose.translation) - Rc @ R.T @ t)
    return out


SIMILARITY = (2.5, [0.1, -0.3, 0.2, 0.9], [1.0, -2.0, 0.5])


def similarity_matrix(scale, rotation_xyzw, translation):
    T = np.eye(4)
    T[:3, :3] = scale * rotation_from_xyzw(rotation_xyzw)
    T[:3, 3] = translation
    return T


def test_align_models_recovers_a_known_similarity(planes_triangulated):
    estimate = moved(planes_triangulated, *SIMILARITY)
    estimate.validate()
    for method, correspondences in (("cameras", len(estimate.images)), ("points", len(estimate.points3D))):
        alignment = plucker.align_models(planes_triangulated, estimate, method=method)
        assert isinstance(alignment, plucker.ModelAlignment)
        assert (alignment.method, alignment.applied, alignment.not_applied) == (method, True, "")
        assert alignment.correspondences == correspondences
        assert alignment.rms < 1e-9
        # reference_from_estimate undoes the move.
        undone = alignment.reference_from_estimate @ similarity_matrix(*SIMILARITY)
        np.testing.assert_allclose(undone, np.eye(4), atol=1e-9)
        # The same numbers as evaluate's (it aligns with the same function).
        report = plucker.evaluate(planes_triangulated, estimate, align=method)
        assert report["alignment_correspondences"] == alignment.correspondences
        assert report["alignment_rms"] == pytest.approx(alignment.rms, abs=1e-12)
    none = plucker.align_models(planes_triangulated, estimate, method="none")
    assert (none.applied, none.not_applied) == (False, "")
    np.testing.assert_array_equal(none.reference_from_estimate, np.eye(4))
    # Too few correspondences: not applied, the identity, and why.
    empty = plucker.align_models(planes_triangulated, plucker.Reconstruction())
    assert not empty.applied and "images" in empty.not_applied and "not_applied" in repr(empty)
    np.testing.assert_array_equal(empty.reference_from_estimate, np.eye(4))
    with pytest.raises(ValueError, match="method"):
        plucker.align_models(planes_triangulated, estimate, method="icp")


def test_compare_shows_both_models_in_one_frame(planes_triangulated, tmp_path):
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    import plucker.view

    estimate = moved(planes_triangulated, *SIMILARITY)
    (alignment, first, second, links), recording = write_recording(
        tmp_path / "compare.rrd", lambda: plucker.view.log_comparison(planes_triangulated, estimate)
    )
    assert alignment.applied and links == len(planes_triangulated.lines3D)
    check_layout(recording, planes_triangulated, rr)
    check_layout(recording, estimate, rr, root="/compare")
    # compare/ carries the similarity; its own coordinates are the estimate's.
    T = alignment.reference_from_estimate
    np.testing.assert_allclose(mat3(single(recording.get("/compare", "Transform3D:mat3x3"))), T[:3, :3], atol=1e-6)
    np.testing.assert_allclose(single(recording.get("/compare", "Transform3D:translation")), T[:3, 3], atol=1e-5)
    # The links join the midpoints of equal LINE3D_IDs in the reference's frame: for an exact copy
    # moved by a similarity they have no length.
    strips = np.asarray(recording.get("/links", "LineStrips3D:strips"))
    assert strips.shape == (len(planes_triangulated.lines3D), 2, 3)
    scene = np.ptp(planes_triangulated.points3D_xyz(), axis=0).max()
    assert np.linalg.norm(strips[:, 0] - strips[:, 1], axis=1).max() < 1e-5 * scene
    midpoints = {i: (line.p1 + line.p2) / 2 for i, line in planes_triangulated.lines3D.items()}
    for line_id, strip in zip(recording.get("/links", "line3D_id"), strips):
        np.testing.assert_allclose(strip[0], midpoints[line_id], atol=1e-5 * scene)


# ---------------------------------------------------------------------------------------------------
# The VGG house: a real model, its PGM images and import-vgg's image maps


def test_the_vgg_house_with_its_images(tmp_path, cli):
    if not (HOUSE / "images").is_dir():
        pytest.skip(f"the VGG model house is not at {HOUSE} (set PLUCKER_SHARED_DIR)")
    rr = pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    cli("import-vgg", "--input", HOUSE, "--output", tmp_path / "vgg", "--quiet")
    reference = tmp_path / "vgg" / "reference"
    result = run_python(
        "-m", "plucker.view", reference, "--images", HOUSE / "images", "--output", tmp_path / "house.rrd"
    )
    assert result.returncode == 0, result.stderr
    model = plucker.Reconstruction.read(reference)
    assert len(model.images) == 10 and len(model.lines3D) > 0
    recording = read_recording(tmp_path / "house.rrd")
    check_layout(recording, model, rr, with_pixels={image.name for image in model.images.values()})
    # The segments are drawn in the original image's pixels: mapped back by image_maps.txt they are the
    # model's.
    maps = plucker.read_image_maps(reference, model)
    for image_id, image in model.images.items():
        A = maps.get(image_id, np.hstack([np.eye(2), np.zeros((2, 1))]))
        logged = np.asarray(recording.get(image_path(rr, image) + "/image/segments", "LineStrips2D:strips"))
        ids = recording.get(image_path(rr, image) + "/image/segments", "segment_id")
        expected = np.array([[model.segments2D[(image_id, i)].p1, model.segments2D[(image_id, i)].p2] for i in ids])
        np.testing.assert_allclose(logged @ A[:, :2].T + A[:, 2], expected, atol=1e-3)
        pixels = read_netpbm(HOUSE / "images" / image.name)
        assert len(single(recording.get(image_path(rr, image) + "/image", "Image:buffer"))) == pixels.size


# ---------------------------------------------------------------------------------------------------
# Without rerun: the core does not need it, the command line says how to install it


def test_the_core_does_not_import_rerun():
    result = run_python("-c", "import sys, plucker; print('rerun' in sys.modules)")
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "False"


def test_help_works_with_and_without_rerun():
    for args in (("-m", "plucker.view", "--help"), ("-c", WITHOUT_RERUN, "--help")):
        result = run_python(*args)
        assert result.returncode == 0, result.stderr
        for option in ("MODEL", "--images", "--compare", "--output", "--spawn", "--color"):
            assert option in result.stdout


def test_a_missing_rerun_gives_the_install_command(planes_reference, tmp_path):
    result = run_python("-c", WITHOUT_RERUN, planes_reference, "--output", tmp_path / "x.rrd")
    assert result.returncode == 1
    assert "rerun-sdk" in result.stderr and "pip install .[viz]" in result.stderr
    assert not (tmp_path / "x.rrd").exists()
    script = (
        "import sys; sys.modules['rerun'] = None\n"
        "import plucker, plucker.view\n"
        f"model = plucker.Reconstruction.read({str(planes_reference)!r})\n"
        "try:\n    plucker.view.log_model(model)\nexcept ImportError as error:\n    print(error)\n"
    )
    result = run_python("-c", script)
    assert result.returncode == 0, result.stderr
    assert "pip install .[viz]" in result.stdout


# ---------------------------------------------------------------------------------------------------
# The PGM/PPM reader the viewer uses for VGG's images


def test_read_netpbm(tmp_path):
    path = tmp_path / "a.pgm"
    path.write_bytes(b"P5 # comment\n3 2\n# another\n255\n" + bytes(range(6)))
    np.testing.assert_array_equal(read_netpbm(path), np.arange(6, dtype=np.uint8).reshape(2, 3))
    path.write_bytes(b"P6\n2 1\n255\n" + bytes([1, 2, 3, 4, 5, 6]))
    assert read_netpbm(path).tolist() == [[[1, 2, 3], [4, 5, 6]]]
    path.write_bytes(b"P5\n2 1\n1000\n" + bytes([3, 232, 0, 7]))  # 16 bits, big-endian
    assert read_netpbm(path).tolist() == [[1000, 7]] and read_netpbm(path).dtype == np.uint16
    for bad, message in (
        (b"P5\n3 2\n255\n" + bytes(5), "truncated"),
        (b"P2\n1 1\n255\n0", "P5 and P6"),
        (b"P5\n3", "truncated netpbm header"),
        (b"P5\n0 2\n255\n", "out of range"),
    ):
        path.write_bytes(bad)
        with pytest.raises(ValueError, match=message):
            read_netpbm(path)
