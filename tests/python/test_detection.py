"""detect_lines on rendered images: the true segments are found, and the result is the CLI's bit for bit."""

import numpy as np
import pytest

import plucker

pytestmark = pytest.mark.skipif(not hasattr(plucker, "detect_lines"), reason="plucker built without plugins/opencv")


def render(width, height, segments, half_width=1.5):
    """A light image with dark anti-aliased strokes along the segments (pixel centres at +0.5)."""
    image = np.full((height, width), 230.0)
    ys, xs = np.mgrid[0:height, 0:width] + 0.5
    for p1, p2 in segments:
        d = p2 - p1
        t = np.clip(((xs - p1[0]) * d[0] + (ys - p1[1]) * d[1]) / d.dot(d), 0.0, 1.0)
        distance = np.hypot(xs - (p1[0] + t * d[0]), ys - (p1[1] + t * d[1]))
        image = np.minimum(image, 230.0 - 200.0 * np.clip(half_width + 0.5 - distance, 0.0, 1.0))
    return image.astype(np.uint8)


def write_pgm(path, image):
    height, width = image.shape
    path.write_bytes(f"P5 {width} {height} 255\n".encode() + image.tobytes())  # OpenCV reads by content


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    root = tmp_path_factory.mktemp("detect")
    model, reference = plucker.simulate(views=3, lines=12, points=10, noise_px=0.0)
    images = root / "images"
    images.mkdir()
    for image_id, image in reference.images.items():
        camera = reference.cameras[image.camera_id]
        strokes = [(s.p1, s.p2) for (i, _), s in reference.segments2D.items() if i == image_id]
        write_pgm(images / image.name, render(camera.width, camera.height, strokes))
    model.write(str(root / "input"))
    return root, model, reference


def test_true_segments_are_found(rendered):
    root, model, reference = rendered
    result = plucker.detect_lines(model, str(root / "images"), num_threads=1)
    assert result.images_detected == 3 and result.images_skipped == 0
    assert result.descriptors.shape == (len(model.segments2D), 32)
    assert len(model.lines3D) == 0
    # A segment crossed by another is found in pieces (the detectors split at the crossing, and lose a few
    # pixels there and at the stroke's ends): measure the share of each true segment that the detections
    # lying on it (both endpoints within 2.5 px) cover. Measured: 0.75 to 1, mean 0.93.
    coverage = []
    truths = [(i, s) for (i, _), s in reference.segments2D.items() if np.linalg.norm(s.p2 - s.p1) > 40]
    for image_id, truth in truths:
        length = np.linalg.norm(truth.p2 - truth.p1)
        normal = np.array([truth.p1[1] - truth.p2[1], truth.p2[0] - truth.p1[0]]) / length
        direction = (truth.p2 - truth.p1) / length
        pieces = sorted(sorted(np.clip([direction.dot(p - truth.p1) for p in (s.p1, s.p2)], 0.0, length))
                        for (i, _), s in model.segments2D.items()
                        if i == image_id and max(abs(normal.dot(p - truth.p1)) for p in (s.p1, s.p2)) < 2.5)
        covered, reach = 0.0, 0.0  # the union of the pieces along the true segment (both edges of a stroke count once)
        for start, end in pieces:
            covered += max(0.0, end - max(start, reach))
            reach = max(reach, end)
        coverage.append(covered / length)
    assert min(coverage) > 0.7, sorted(coverage)
    assert np.mean(coverage) > 0.9, sorted(coverage)


def test_equals_the_cli(rendered, cli, tmp_path):
    root, _, _ = rendered
    cli("detect-lines", "--input", root / "input", "--images", root / "images", "--output", tmp_path / "cpp", "--quiet")
    model = plucker.Reconstruction.read(str(root / "input"))
    plucker.detect_lines(model, str(root / "images"))
    assert model == plucker.Reconstruction.read(str(tmp_path / "cpp"))


def test_edge_samples_equal_the_cli_and_round_trip(rendered, cli, tmp_path):
    root, _, _ = rendered
    cli("detect-lines", "--input", root / "input", "--images", root / "images", "--output", tmp_path / "cpp",
        "--edge-samples", "3", "--quiet")
    model = plucker.Reconstruction.read(str(root / "input"))
    plucker.detect_lines(model, str(root / "images"), edge_samples=3)
    assert model == plucker.Reconstruction.read(str(tmp_path / "cpp"))
    counts = [len(s.samples) for s in model.segments2D.values()]
    assert max(counts) == 3 and sum(counts) > 2 * len(counts)
    for s in model.segments2D.values():
        assert s.samples.shape == (len(s.samples), 2)
        for p in s.samples:  # strictly between the endpoints, within a pixel of the segment's line
            d = s.p2 - s.p1
            t = (p - s.p1).dot(d) / d.dot(d)
            assert 0.0 < t < 1.0
            v = p - s.p1
            assert abs(d[0] * v[1] - d[1] * v[0]) / np.linalg.norm(d) < 1.0
    model.write(str(tmp_path / "py"))
    assert (tmp_path / "py" / "lines2D_samples.txt").read_text() == (tmp_path / "cpp" / "lines2D_samples.txt").read_text()
    segment = next(iter(model.segments2D.values()))
    segment.samples = [[1.0, 2.0], [3.0, 4.0]]
    assert segment.samples.tolist() == [[1.0, 2.0], [3.0, 4.0]]
    with pytest.raises(ValueError, match="samples"):
        segment.samples = [[1.0, 2.0, 3.0]]
    with pytest.raises(ValueError, match="samples"):
        segment.samples = [[1.0, float("nan")]]


def test_missing_images_are_reported(rendered, tmp_path):
    _, model, _ = rendered
    with pytest.raises(plucker.ModelError):
        plucker.detect_lines(model.copy(), str(tmp_path / "nothing-here"))
    with pytest.raises(plucker.ModelError, match="detector"):
        plucker.detect_lines(model.copy(), str(tmp_path), detector="hough")
