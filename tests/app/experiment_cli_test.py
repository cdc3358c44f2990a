#!/usr/bin/env python3
"""`playmaker experiment` from outside (issue 14): the real binary, its files and exit codes.

Usage: experiment_cli_test.py PLAYMAKER_BINARY
Runs a small play comparison (1 trial per pair), its two shards and their merge, the adaptation
experiment and the rule comparison, and checks what they print and write: the Markdown table, the
CSV, the JSON fields, and that every PNG is one by its published layout (the 8-byte signature,
then an IHDR chunk of 13 bytes with the width and height). Bad input exits 1 or 2 saying what.
"""
import json
import os
import pty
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
    p = subprocess.run([BIN, "experiment", *args], capture_output=True, text=True, timeout=600)
    check(p.returncode == expect,
          f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


def check_png(path):
    data = Path(path).read_bytes()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: no PNG signature")
    length, kind = struct.unpack(">I4s", data[8:16])
    check(kind == b"IHDR" and length == 13, f"{path}: the first chunk is not a 13-byte IHDR")
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    crc = struct.unpack(">I", data[29:33])[0]
    check(crc == zlib.crc32(data[12:29]) & 0xFFFFFFFF, f"{path}: IHDR CRC is wrong")
    check(width >= 400 and height >= 300, f"{path}: {width} x {height} is too small to read")
    check(depth == 8 and colour in (2, 6), f"{path}: not 8-bit colour")
    check(data[-12:-8] == b"\x00\x00\x00\x00" and data[-8:-4] == b"IEND", f"{path}: no IEND")


with tempfile.TemporaryDirectory() as tmp:
    out = Path(tmp)
    whole = run("plays", "--trials", "1", "--seed", "4", "--out", str(out / "whole"))
    check("| block |" in whole.stdout and "The paper's Table 2" in whole.stdout,
          "plays: no Markdown table on stdout")
    for ext in ("md", "csv", "json", "png"):
        check((out / "whole" / f"table2.{ext}").exists(), f"plays: no table2.{ext}")
    check_png(out / "whole" / "table2.png")
    j = json.loads((out / "whole" / "table2.json").read_text())
    cell = j["defenders"]["active_def"]["shoot_noaim_screen"]
    check(cell["trials"] == 1 and cell["successes"] in (0, 1), "plays: JSON counts")
    check(set(cell) >= {"trials", "successes", "rate", "ci95"}, "plays: JSON fields")
    csv = (out / "whole" / "table2.csv").read_text().splitlines()
    check(len(csv) == 13 and csv[0].startswith("defender,play,trials,successes,rate,ci95_lo"),
          "plays: CSV rows")

    for k in (1, 2):
        run("plays", "--trials", "1", "--seed", "4", "--shard", f"{k}/2", "--out",
            str(out / "shards"))
    shard_files = sorted(str(p) for p in (out / "shards").glob("table2-shard-*.json"))
    check(len(shard_files) == 2, f"shards: {shard_files}")
    merged = run("merge", *shard_files, "--out", str(out / "merged"))
    check((out / "merged" / "table2.md").read_text() == (out / "whole" / "table2.md").read_text(),
          "merge: the merged table is not the whole run's")
    half = run("merge", shard_files[0], "--out", str(out / "half"))
    check("not the whole run" in half.stderr, "merge of one shard does not say it is partial")
    twice = run("merge", shard_files[0], shard_files[0], "--out", str(out / "x"), expect=1)
    check("counted twice" in twice.stderr, "merge: a shard given twice is not refused")

    adapt = run("adapt", "--runs", "300", "--trials", "30", "--json", "--defender", "block",
                "--out", str(out / "adapt"))
    a = json.loads(adapt.stdout)
    check(len(a["esr"]) == 30 and set(a["selection"]) == {
        "shoot_aim_rebound", "shoot_noaim_rebound", "shoot_aim_screen", "shoot_noaim_screen"},
        "adapt: JSON esr/selection")
    check(abs(a["random"] - 0.5725) < 1e-9 and abs(a["best"] - 0.723) < 1e-9, "adapt: bounds")
    check(a["random"] <= a["esr"][-1] <= a["best"], "adapt: ESR outside its bounds")
    check_png(out / "adapt" / "figure1-normalized.png")
    ours = run("adapt", "--table", str(out / "whole" / "table2.csv"), "--runs", "100",
               "--trials", "10", "--defender", "brick", "--rule", "thompson", "--out",
               str(out / "ours"))
    check("brick (thompson rule" in ours.stdout, f"adapt on our table: {ours.stdout}")

    compare = run("compare", "--runs", "200", "--trials", "25", "--out", str(out / "cmp"))
    for rule in ("normalized", "multiplicative", "exp3", "thompson"):
        check(f"| block | {rule} |" in compare.stdout, f"compare: no row for {rule}")
    check_png(out / "cmp" / "compare-paper.png")

    # On a terminal (a pty as stderr) a progress bar is drawn in place; on a pipe (above) nothing.
    master, slave = pty.openpty()
    p = subprocess.Popen([BIN, "experiment", "plays", "--trials", "1", "--out", str(out / "tty")],
                         stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    seen = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the child closed its end
            break
        if not chunk:
            break
        seen += chunk
    os.close(master)
    check(p.wait(timeout=600) == 0, "plays on a terminal failed")
    check(b"\rtrials  [" in seen and b"12/12" in seen and b"left" in seen,
          f"no progress bar on a terminal: {seen[-300:]!r}")
    check(b"trials  [" not in whole.stderr.encode(), "a progress bar on a pipe")

    bad_shard = run("plays", "--shard", "3/2", "--out", str(out / "x"), expect=2)
    check("--shard" in bad_shard.stderr, "a bad --shard does not say so")
    (out / "broken.csv").write_text("defender,play,trials,successes\nblock,shoot_aim_rebound,2,5\n")
    broken = run("adapt", "--table", str(out / "broken.csv"), "--out", str(out / "x"), expect=1)
    check("broken.csv:2: error: 5 successes of 2 trials" in broken.stderr,
          f"a bad table does not say where: {broken.stderr}")

print("experiment CLI:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
