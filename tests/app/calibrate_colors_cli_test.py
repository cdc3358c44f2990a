#!/usr/bin/env python3
"""`playmaker calibrate-colors` from outside (issue 19): overlap warnings, per-class margins, and
no file written when it exits with an error.

Usage: calibrate_colors_cli_test.py PLAYMAKER_BINARY
Writes a PNG (by its published layout: signature, IHDR, IDAT, IEND) with an orange half and a pink
half, samples both, and checks: apart, the file is written and its header names the image and the
samples; with orange's margins widened over pink (--margin orange:60,180) the overlap is reported
with the pink samples orange takes, the exit is 3 and no file is written; --allow-overlap writes
it; a malformed --margin is refused.
"""
import struct
import subprocess
import sys
import tempfile
import zlib
from pathlib import Path

BIN = sys.argv[1]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args, expect=0):
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=120)
    check(p.returncode == expect,
          f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stdout}\n{p.stderr}")
    return p


def write_png(path, width, height, pixel):
    """An 8-bit RGB PNG; pixel(x, y) -> (r, g, b)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    rows = b"".join(b"\x00" + b"".join(bytes(pixel(x, y)) for x in range(width))
                    for y in range(height))
    path.write_bytes(b"\x89PNG\r\n\x1a\n"
                     + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                     + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


with tempfile.TemporaryDirectory() as tmp:
    image = Path(tmp) / "frame.png"
    write_png(image, 60, 40, lambda x, y: (255, 128, 0) if x < 30 else (255, 0, 255))
    samples = ["--sample", "orange:10,20,3", "--sample", "pink:45,20,3"]

    apart = Path(tmp) / "apart.yaml"
    p = run("calibrate-colors", "--image", str(image), *samples, "--output", str(apart))
    check(apart.exists(), "separated classes: no file written")
    header = apart.read_text() if apart.exists() else ""
    check(str(image) in header and "orange:10,20,3" in header and "pink:45,20,3" in header,
          f"the header does not say where the thresholds came from:\n{header[:400]}")
    check("no two classes' boxes overlap" in p.stdout, f"apart: {p.stdout!r}")

    over = Path(tmp) / "over.yaml"
    p = run("calibrate-colors", "--image", str(image), *samples, "--margin", "orange:60,180",
            "--output", str(over), expect=3)
    check(not over.exists() and not Path(str(over) + ".tmp").exists(),
          "a file was written although the exit was an error")
    check("orange and pink overlap" in p.stdout and "where orange wins" in p.stdout,
          f"the overlap is not reported: {p.stdout!r}")
    check("49 of pink's 49 samples lie in orange's box (seen as orange)" in p.stdout,
          f"the pink samples orange takes are not counted: {p.stdout!r}")
    check("not written" in p.stderr and "--allow-overlap" in p.stderr, f"stderr: {p.stderr!r}")

    p = run("calibrate-colors", "--image", str(image), *samples, "--margin", "orange:60,180",
            "--output", str(over), "--allow-overlap")
    check(over.exists() and "overlaps allowed" in over.read_text(), "--allow-overlap")

    bad = Path(tmp) / "bad.yaml"
    p = run("calibrate-colors", "--image", str(image), *samples, "--margin", "orange:3",
            "--output", str(bad), expect=2)
    check(not bad.exists() and "CLASS:LUMA,CHROMA" in p.stderr, f"bad --margin: {p.stderr!r}")
    p = run("calibrate-colors", "--image", str(image), *samples, "--margin", "purple:3,3",
            "--output", str(bad), expect=2)
    check("unknown colour class 'purple'" in p.stderr, f"unknown class: {p.stderr!r}")

if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
print("ok")
