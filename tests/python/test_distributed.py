"""plucker.distributed: map-lines on a Dask cluster writes `plucker map-lines`' files byte for byte.

A LocalCluster of two worker processes (shared by the tests of this file) on a simulated model with
rendered images and on VGG's model house; an external `dask scheduler` and two `dask worker` processes
on 127.0.0.1, one killed while it holds a task; an unreachable scheduler; an undecodable image.
"""

import os
import pathlib
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

import plucker

from conftest import SOURCE_DIR
from test_detection import render, write_pgm

distributed = pytest.importorskip("distributed", reason="dask[distributed] is not installed (the `distributed` extra)")
pytestmark = pytest.mark.skipif(not hasattr(plucker, "map_lines"), reason="plucker built without OpenCV (map_lines)")

import plucker.distributed  # noqa: E402 - after the skips

SHARED = pathlib.Path(os.environ.get("PLUCKER_SHARED_DIR", SOURCE_DIR.parent / "shared"))
HOUSE = SHARED / "data" / "vgg" / "model_house"
FILES = ["cameras.txt", "images.txt", "points3D.txt", "lines2D.txt", "lines3D.txt", "lines2D_descriptors.bin",
         "line_matches.txt"]


def cli_path():
    path = os.environ.get("PLUCKER_CLI", "")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("PLUCKER_CLI does not name the plucker executable (CTest's python_package_test sets it)")
    return path


def run_cli(*args):
    """`plucker map-lines ...`: (exit code, stderr)."""
    result = subprocess.run([cli_path(), "map-lines", *map(str, args), "--quiet"], capture_output=True, text=True)
    return result.returncode, result.stderr


def run_distributed(*args, timeout=120):
    """`python -m plucker.distributed map-lines ...`: (exit code, stderr)."""
    result = subprocess.run([sys.executable, "-m", "plucker.distributed", "map-lines", *map(str, args)],
                            capture_output=True, text=True, timeout=timeout)
    return result.returncode, result.stderr


def assert_same_files(expected, actual):
    names = sorted(p.name for p in pathlib.Path(expected).iterdir())
    assert set(FILES) <= set(names), names
    assert names == sorted(p.name for p in pathlib.Path(actual).iterdir())
    for name in names:
        assert (pathlib.Path(actual) / name).read_bytes() == (pathlib.Path(expected) / name).read_bytes(), name


def write_map(model, result, input_dir, images, output):
    """The map as the runner's command line writes it (MapLinesOutput: the CLI's writer)."""
    out = plucker._ext.open_map_lines_output(str(input_dir), str(images), str(output))
    out.write(model, result)
    out.release()


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """A simulated model (8 views of two walls) with rendered images, its segments still to detect."""
    root = tmp_path_factory.mktemp("distributed")
    model, reference = plucker.simulate(views=8, lines=40, points=200, noise_px=0.0, width=640, height=480, focal=560)
    images = root / "images"
    images.mkdir()
    for image_id, image in reference.images.items():
        camera = reference.cameras[image.camera_id]
        strokes = [(s.p1, s.p2) for (i, _), s in reference.segments2D.items() if i == image_id]
        write_pgm(images / image.name, render(camera.width, camera.height, strokes))
    model.segments2D.clear()
    model.lines3D.clear()
    model.write(str(root / "input"))
    rc, stderr = run_cli("--input", root / "input", "--images", images, "--output", root / "cli")
    assert rc == 0, stderr
    return root


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def test_two_workers_write_the_clis_files(scene, client, tmp_path):
    model = plucker.Reconstruction.read(str(scene / "input"))
    result = plucker.distributed.map_lines(model, scene / "images", client)
    assert result.lines > 10 and result.images_skipped == 0
    assert len(client.scheduler_info()["workers"]) == 2
    write_map(model, result, scene / "input", scene / "images", tmp_path / "out")
    assert_same_files(scene / "cli", tmp_path / "out")
    # Shipped images (no shared folder): the same bytes.
    model = plucker.Reconstruction.read(str(scene / "input"))
    result = plucker.distributed.map_lines(model, scene / "images", client, ship_images=True)
    write_map(model, result, scene / "input", scene / "images", tmp_path / "shipped")
    assert_same_files(scene / "cli", tmp_path / "shipped")


def test_a_worker_runs_opencvs_loops_on_one_thread_and_the_client_keeps_its_own(client):
    # plucker.distributed._tune_worker, on each worker's first task: one thread per worker thread.
    before = plucker._ext.opencv_threads()
    for address in client.scheduler_info()["workers"]:
        client.submit(plucker.distributed._detect, [], workers=[address], pure=False).result()
    assert set(client.run(lambda: plucker._ext.opencv_threads()).values()) == {1}
    assert plucker._ext.opencv_threads() == before


def test_the_command_line_on_the_vgg_house_writes_the_clis_files(tmp_path):
    if not (HOUSE / "images").is_dir():
        pytest.skip(f"the VGG model house is not at {HOUSE} (set PLUCKER_SHARED_DIR)")
    subprocess.run([cli_path(), "import-vgg", "--input", HOUSE, "--output", tmp_path / "vgg", "--quiet"], check=True)
    source = tmp_path / "vgg" / "input"
    rc, stderr = run_cli("--input", source, "--images", HOUSE / "images", "--output", tmp_path / "cli")
    assert rc == 0, stderr
    rc, stderr = run_distributed("--local", 2, "--input", source, "--images", HOUSE / "images",
                                 "--output", tmp_path / "dask")
    assert rc == 0, stderr
    assert "2 workers" in stderr and "line map:" in stderr, stderr
    assert_same_files(tmp_path / "cli", tmp_path / "dask")
    # The CLI's output rules: a non-empty output is refused before any work, and kept.
    before = (tmp_path / "dask" / "lines3D.txt").read_bytes()
    rc, stderr = run_distributed("--local", 1, "--input", source, "--images", HOUSE / "images",
                                 "--output", tmp_path / "dask")
    assert rc == 1 and "--overwrite" in stderr, stderr
    assert (tmp_path / "dask" / "lines3D.txt").read_bytes() == before


def test_an_undecodable_image_is_named_and_skipped_as_the_cli_skips_it(scene, client, tmp_path):
    images = tmp_path / "images"
    shutil.copytree(scene / "images", images)
    model = plucker.Reconstruction.read(str(scene / "input"))
    broken = model.images[2].name
    (images / broken).write_bytes(b"not an image")
    rc, cli_stderr = run_cli("--input", scene / "input", "--images", images, "--output", tmp_path / "cli")
    assert rc == 1 and broken in cli_stderr, cli_stderr
    result = plucker.distributed.map_lines(model, images, client)
    assert result.images_skipped == 1
    assert any(broken in warning for warning in result.warnings), result.warnings
    write_map(model, result, scene / "input", images, tmp_path / "out")
    assert_same_files(tmp_path / "cli", tmp_path / "out")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_an_unreachable_scheduler_is_named_and_nothing_is_written(scene, tmp_path):
    address = f"tcp://127.0.0.1:{free_port()}"
    start = time.monotonic()
    rc, stderr = run_distributed("--scheduler", address, "--timeout", 2, "--input", scene / "input",
                                 "--images", scene / "images", "--output", tmp_path / "out")
    assert rc == 1, stderr
    assert address in stderr and "cannot reach the Dask scheduler" in stderr, stderr
    assert not (tmp_path / "out").exists()
    assert time.monotonic() - start < 60


def dask_command(*args):
    dask = pathlib.Path(sys.executable).with_name("dask")
    return [str(dask), *args] if dask.exists() else [sys.executable, "-m", "dask", *args]


def test_a_worker_killed_mid_run_changes_nothing(scene, tmp_path):
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    processes = [subprocess.Popen(dask_command("scheduler", "--host", "127.0.0.1", "--port", str(port),
                                               "--no-dashboard"), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        for _ in range(2):  # no nanny: a killed worker stays dead, its tasks must run on the other one
            processes.append(subprocess.Popen(dask_command("worker", address, "--nthreads", "1", "--no-nanny",
                                                           "--no-dashboard"),
                                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        with distributed.Client(address, timeout=30) as c:
            c.wait_for_workers(2, timeout=30)
            pids = c.run(os.getpid)  # worker address -> pid
            killed = {}

            def kill_one_with_a_task():
                # As soon as a worker is processing one of the run's tasks, kill it (SIGKILL: no goodbye).
                deadline = time.monotonic() + 30
                while not killed and time.monotonic() < deadline:
                    for worker, keys in c.processing().items():
                        if any("plucker-" in str(key) for key in keys):
                            os.kill(pids[worker], signal.SIGKILL)
                            killed[worker] = [str(key) for key in keys]
                            return
                    time.sleep(0.002)

            watcher = threading.Thread(target=kill_one_with_a_task)
            watcher.start()
            model = plucker.Reconstruction.read(str(scene / "input"))
            result = plucker.distributed.map_lines(model, scene / "images", c)
            watcher.join()
            assert killed, "no worker was seen holding a task"
            assert len(c.scheduler_info()["workers"]) == 1
        write_map(model, result, scene / "input", scene / "images", tmp_path / "out")
        assert_same_files(scene / "cli", tmp_path / "out")
    finally:
        for process in reversed(processes):
            process.kill()
            process.wait(timeout=30)


def test_a_scheduler_lost_mid_run_is_named_and_nothing_is_written(scene, tmp_path):
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    scheduler = subprocess.Popen(dask_command("scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"),
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = subprocess.Popen(dask_command("worker", address, "--nthreads", "1", "--no-dashboard"),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        with distributed.Client(address, timeout=30) as c:
            c.wait_for_workers(1, timeout=30)
        run = subprocess.Popen([sys.executable, "-m", "plucker.distributed", "map-lines", "--scheduler", address,
                                "--timeout", "3", "--input", scene / "input", "--images", scene / "images", "--output", tmp_path / "out"],
                               stderr=subprocess.PIPE, text=True)
        stderr = []
        for line in run.stderr:  # connected: "... tcp://...: 1 workers; dashboard ..."; then the scheduler dies
            stderr.append(line)
            if "workers; dashboard" in line:
                scheduler.kill()
        assert run.wait(timeout=120) == 1, "".join(stderr)
        assert any(f"lost the Dask scheduler at {address}" in line for line in stderr), "".join(stderr)
        assert not (tmp_path / "out").exists()
    finally:
        for process in (worker, scheduler):
            process.kill()
            process.wait(timeout=30)


def test_the_command_lines_detection_and_matching_flags_reach_the_job():
    args = plucker.distributed._parser().parse_args(
        ["map-lines", "--local", "1", "--input", "in", "--images", "img", "--output", "out", "--edge-samples", "3",
         "--polarity", "--subpixel", "--neighbors", "4"])
    options = plucker.distributed._job_options(args)
    assert options["edge_samples"] == 3 and options["subpixel"] is True
    assert options["matching"].use_polarity and options["matching"].num_neighbors == 4
    options = plucker.distributed._job_options(plucker.distributed._parser().parse_args(
        ["map-lines", "--local", "1", "--input", "in", "--images", "img", "--output", "out"]))
    assert options == {}  # unset flags keep the C++ defaults
