"""Binary PGM/PPM images (netpbm P5/P6) as numpy arrays, for the viewer (plucker.view).

Why here: rerun's EncodedImage takes JPEG and PNG only, and the datasets plucker is tested on (the
Oxford VGG multiview sets, the house among them) ship .pgm files. The format is a short text header
and raw samples, so reading it needs no imaging library; anything else (ASCII P2/P3, PAM, a
truncated file) is refused with a message naming the file.
"""

from __future__ import annotations

import pathlib

import numpy as np

SUFFIXES = (".pgm", ".ppm", ".pnm")


def read_netpbm(path) -> np.ndarray:
    """(H, W) for P5, (H, W, 3) for P6; uint8 for maxval < 256, uint16 otherwise. ValueError if not."""
    path = pathlib.Path(path)
    data = path.read_bytes()
    fields = []
    pos = 0
    # Four header fields (magic, width, height, maxval) separated by whitespace and '#' comments,
    # then exactly one whitespace byte before the samples.
    while len(fields) < 4:
        while pos < len(data) and data[pos : pos + 1].isspace():
            pos += 1
        if pos < len(data) and data[pos : pos + 1] == b"#":
            end = data.find(b"\n", pos)
            pos = len(data) if end < 0 else end + 1
            continue
        start = pos
        while pos < len(data) and not data[pos : pos + 1].isspace() and data[pos : pos + 1] != b"#":
            pos += 1
        if start == pos:
            raise ValueError(f"{path}: truncated netpbm header")
        fields.append(data[start:pos])
    pos += 1
    magic = fields[0]
    if magic not in (b"P5", b"P6"):
        raise ValueError(f"{path}: not a binary PGM/PPM (magic {magic[:8]!r}; only P5 and P6 are read)")
    try:
        width, height, maxval = (int(field) for field in fields[1:])
    except ValueError:
        raise ValueError(f"{path}: netpbm header fields are not integers") from None
    if width <= 0 or height <= 0 or not 0 < maxval < 65536:
        raise ValueError(f"{path}: netpbm header out of range ({width}x{height}, maxval {maxval})")
    channels = 1 if magic == b"P5" else 3
    dtype = np.dtype(np.uint8) if maxval < 256 else np.dtype(">u2")
    count = width * height * channels
    if len(data) - pos < count * dtype.itemsize:
        raise ValueError(f"{path}: truncated ({len(data) - pos} bytes of samples, {count * dtype.itemsize} needed)")
    samples = np.frombuffer(data, dtype=dtype, count=count, offset=pos)
    if dtype.itemsize == 2:
        samples = samples.astype(np.uint16)
    shape = (height, width) if channels == 1 else (height, width, 3)
    return samples.reshape(shape)
