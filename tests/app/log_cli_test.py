#!/usr/bin/env python3
"""`playmaker sim --log`, `log info`, `log replay` and `report` from outside (issue 15).

Usage: log_cli_test.py PLAYMAKER_BINARY
Records 5 s of a simulated match (plain and gzipped), reads the container back here by its
published layout (ssl-protocols.md §4: "SSL_LOG_FILE", int32 BE version 1, records of int64 BE
time, int32 BE type, int32 BE size, payload), and checks what `log info` says of it, of a copy cut
mid-record and of a file that is not a log; replays the log (our controller again, tick for
tick: the same frame records) and writes its report.
"""
import gzip
import json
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


def run(*args, expect=0):
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=600)
    check(p.returncode == expect, f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


def records(data):
    check(data[:12] == b"SSL_LOG_FILE" and struct.unpack(">i", data[12:16])[0] == 1, "header")
    i, out = 16, []
    while i + 16 <= len(data):
        t, kind, size = struct.unpack(">qii", data[i:i + 16])
        if i + 16 + size > len(data):
            break
        out.append((t, kind, data[i + 16:i + 16 + size]))
        i += 16 + size
    return out, i


with tempfile.TemporaryDirectory() as tmp:
    plain, packed = Path(tmp) / "m.log", Path(tmp) / "m.log.gz"
    sim = run("sim", "--duration", "5", "--json", "--log", str(plain))
    check(json.loads(sim.stdout)["log"]["records"] > 0, "sim --json has no log section")
    run("sim", "--duration", "5", "--log", str(packed))
    data = plain.read_bytes()
    recs, end = records(data)
    # The same seeded game gzipped: the same records (but for our frame records' tick times).
    unpacked, _ = records(gzip.decompress(packed.read_bytes()))
    check([(t, k) for t, k, _ in unpacked] == [(t, k) for t, k, _ in recs] and
          [p for _, k, p in unpacked if k != 1000] == [p for _, k, p in recs if k != 1000],
          "the .gz does not hold the plain log's records")
    check(end == len(data), "the plain log does not end on a record boundary")
    kinds = {}
    for _, kind, _ in recs:
        kinds[kind] = kinds.get(kind, 0) + 1
    check(kinds.get(4, 0) >= 290 and kinds.get(1000, 0) == 600 and kinds.get(3, 0) >= 1,
          f"record counts by type: {kinds}")
    times = [t for t, _, _ in recs]
    check(times == sorted(times) and abs(times[-1] * 1e-9 - 5.0) < 0.05, "timestamps")

    info = json.loads(run("log", "info", "--json", str(packed)).stdout)
    check(info["records"] == len(recs) and info["by_type"].get("vision-2014") == kinds[4],
          f"log info counts: {info}")
    check(set(info["playmaker"]) == {"blue", "yellow"} and info["playmaker"]["blue"]["plays"],
          "log info: no plays for each team")
    check(abs(info["duration_s"] - 5.0) < 0.05 and not info["truncated"], "log info duration")
    text = run("log", "info", str(packed)).stdout
    check("Playmaker blue" in text and "vision-2014" in text, f"log info text: {text}")

    cut = Path(tmp) / "cut.log"
    cut.write_bytes(data[:len(data) - 7])
    cut_info = json.loads(run("log", "info", "--json", str(cut)).stdout)
    check(cut_info["truncated"] and cut_info["records"] == len(recs) - 1, f"cut log: {cut_info}")
    notes = Path(tmp) / "notes.txt"
    notes.write_text("not a log\n")
    bad = run("log", "info", str(notes), expect=1)
    check("not an SSL log file" in bad.stderr and "notes.txt" in bad.stderr, f"not a log: {bad.stderr}")
    nowhere = run("sim", "--duration", "1", "--log", str(Path(tmp) / "no" / "dir" / "x.log"), expect=1)
    check("x.log: cannot be written" in nowhere.stderr, f"unwritable log: {nowhere.stderr}")

    # The replay: the same controller on the same input makes the same records, tick for tick.
    replay = run("log", "replay", str(plain)).stdout
    check("Against the log's own frame records: 600 of 600 ticks the same" in replay,
          f"log replay: {replay[-400:]}")
    check(" blue " in replay and " yellow " in replay and "play " in replay, "log replay lines")
    again = Path(tmp) / "again.log.gz"
    run("log", "replay", "--out", str(again), str(plain))
    again_info = json.loads(run("log", "info", "--json", str(again)).stdout)
    check(again_info["records"] == len(recs) and again_info["by_type"] == info["by_type"],
          f"replay --out: {again_info}")
    lines = [json.loads(l) for l in
             run("log", "replay", "--team", "yellow", "--json", str(plain)).stdout.splitlines()]
    check(lines and all(l["team"] == "yellow" and "predicates" in l for l in lines),
          "replay --json: one object a line, for the team asked")
    bad_replay = run("log", "replay", str(notes), expect=1)
    check("notes.txt" in bad_replay.stderr, f"replay of a non-log: {bad_replay.stderr}")

    # The report: the summary on stdout, Markdown and PNG plots in the folder.
    out = Path(tmp) / "report"
    summary = run("report", str(packed), "--out", str(out)).stdout
    check("Score:" in summary and "sel" in summary and "weight" in summary, f"report: {summary}")
    md = (out / "report.md").read_text()
    check("| play | selected |" in md and "blue-weights.png" in md, "report.md")
    for png in ("blue-weights.png", "blue-outcomes.png", "yellow-weights.png"):
        check((out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f"{png} is not a PNG")
    default = run("report", str(plain)).stdout
    check((Path(tmp) / "m-report" / "report.md").exists(), f"report's default folder: {default}")

print("log CLI:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
