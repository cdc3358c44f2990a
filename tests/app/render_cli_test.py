#!/usr/bin/env python3
"""`playmaker render` from outside (issue 15): its files, its messages and its exit codes.

Usage: render_cli_test.py PLAYMAKER_BINARY
Records 3 s of a simulated match, then draws it as a PNG (read back here by its published layout:
the signature and the IHDR chunk's size), an SVG and a short video, and checks what the command
says of a moment past the log's end, of a file that is not there and of a command line without an
output. And that image and video I/O come from the media module, loaded only when used: the
executable does not link OpenCV's imgcodecs or videoio (ldd), the video is written through the
module, and a module that cannot be found is an error that says where it was looked for.
"""
import os
import struct
import subprocess
import sys
import tempfile
from pathlib import Path

BIN = sys.argv[1]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args, expect=0, env=None):
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=600, env=env)
    check(p.returncode == expect, f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


with tempfile.TemporaryDirectory() as tmp:
    log = Path(tmp) / "m.log.gz"
    run("sim", "--duration", "3", "--log", str(log))

    png = Path(tmp) / "at1.png"
    run("render", str(log), "--png", str(png), "--at", "1")
    data = png.read_bytes() if png.exists() else b""
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "the PNG's signature")
    if len(data) >= 24:
        check(data[12:16] == b"IHDR" and struct.unpack(">II", data[16:24]) == (1280, 720),
              f"the PNG is not 1280 x 720: {struct.unpack('>II', data[16:24])}")

    small = Path(tmp) / "small.png"
    run("render", str(log), "--png", str(small), "--at", "2", "--width", "640", "--height", "360",
        "--team", "blue")
    data = small.read_bytes() if small.exists() else b""
    check(len(data) >= 24 and struct.unpack(">II", data[16:24]) == (640, 360), "--width --height")

    svg = Path(tmp) / "at1.svg"
    run("render", str(log), "--svg", str(svg), "--at", "1")
    text = svg.read_text() if svg.exists() else ""
    check(text.startswith("<?xml") and "<svg" in text, "the SVG")

    # Past the end: the last moment, and a word about it.
    late = Path(tmp) / "late.png"
    p = run("render", str(log), "--png", str(late), "--at", "100")
    check(late.exists(), "no picture past the log's end")
    check("ends at" in p.stderr, f"past the end, stderr says: {p.stderr!r}")

    mp4 = Path(tmp) / "m.mp4"
    p = run("render", str(log), "--video", str(mp4), "--from", "0.5", "--to", "2.5", "--speed", "2",
            "--fps", "10", "--width", "320", "--height", "180")
    check(mp4.exists() and mp4.stat().st_size > 1000, "no video")
    check("11 frames" in p.stdout, f"2 s of log at 2x and 10 fps is 11 frames: {p.stdout!r}")

    p = run("render", str(log), expect=2)
    check("--png" in p.stderr, f"without an output: {p.stderr!r}")
    missing = Path(tmp) / "missing.log"
    p = run("render", str(missing), "--png", str(png), expect=1)
    check(str(missing) in p.stderr, f"a missing log is not named: {p.stderr!r}")
    p = run("render", str(log), "--video", str(Path(tmp) / "no" / "such" / "dir.mp4"), expect=1)
    check("dir.mp4" in p.stderr, f"an unwritable video is not named: {p.stderr!r}")

    # Startup loads no image or video I/O: those ~230 libraries come with the module, on first use.
    deps = subprocess.run(["ldd", BIN], capture_output=True, text=True).stdout
    check("libopencv_videoio" not in deps and "libopencv_imgcodecs" not in deps,
          "the executable links OpenCV's video or image I/O at startup")
    check(len(deps.splitlines()) < 100, f"the executable loads {len(deps.splitlines())} libraries")
    # A module that is not there: the render says so, naming the place, and nothing is written.
    nowhere = Path(tmp) / "nowhere" / "libplaymaker_media.so"
    lost = Path(tmp) / "lost.mp4"
    p = run("render", str(log), "--video", str(lost), "--to", "0.5", expect=1,
            env={**os.environ, "PLAYMAKER_MEDIA_MODULE": str(nowhere)})
    check(str(nowhere) in p.stderr and "image and video support is unavailable" in p.stderr,
          f"a missing media module: {p.stderr!r}")
    check(not lost.exists(), "a video file was made without the module")
    # Drawing a PNG needs no module (cairo writes it).
    run("render", str(log), "--png", str(Path(tmp) / "cairo.png"), "--at", "1",
        env={**os.environ, "PLAYMAKER_MEDIA_MODULE": str(nowhere)})

if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
print("ok")
