#!/usr/bin/env python3
"""`playmaker league` from outside (issue 17): the real binary, its files and exit codes.

Usage: league_cli_test.py PLAYMAKER_BINARY SOURCE_DIR
Plays a small league (main against naive, two 20-second matches) from the source tree, and checks
that the three files agree (the CSV's rows and sums are the table's), that its two shards merge
into the same table, that one job gives what two do, that a FILE:fixed team and --realism are
recorded (and a realistic shard is not merged with an ideal one), and that bad input exits 2
saying what.
"""
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

BIN, SOURCE = sys.argv[1], sys.argv[2]
TEAMS = ["--teams", "plays/main.plb", "plays/naive.plb"]
SMALL = [*TEAMS, "--matches", "2", "--duration", "20"]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args, expect=0):
    p = subprocess.run([BIN, "league", *args], capture_output=True, text=True, timeout=300,
                       cwd=SOURCE)
    check(p.returncode == expect,
          f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


with tempfile.TemporaryDirectory() as tmp:
    out = Path(tmp)
    whole = run(*SMALL, "--jobs", "2", "--out", str(out / "whole"))
    for name in ("league.md", "league.csv", "league.json"):
        check((out / "whole" / name).exists(), f"no {name}")
    check("plays/main.plb vs plays/naive.plb" in whole.stdout, f"no pairing line:\n{whole.stdout}")

    rows = list(csv.DictReader((out / "whole" / "league.csv").open()))
    check(len(rows) == 2, f"CSV: {len(rows)} rows, not 2")
    check([r["seed"] for r in rows] == ["1", "2"], "CSV: the seeds are not 1 and 2")
    check(rows[0]["blue"] == "plays/main.plb" and rows[1]["blue"] == "plays/naive.plb",
          "CSV: main is not blue in the even match and yellow in the odd one")
    check(all(abs(float(r["sim_s"]) - 20.0) < 0.5 for r in rows), "CSV: matches are not 20 s")
    goals = {"plays/main.plb": [0, 0], "plays/naive.plb": [0, 0]}  # for, against
    for r in rows:
        b, y = int(r["score_blue"]), int(r["score_yellow"])
        goals[r["blue"]][0] += b
        goals[r["blue"]][1] += y
        goals[r["yellow"]][0] += y
        goals[r["yellow"]][1] += b

    j = json.loads((out / "whole" / "league.json").read_text())
    check(j["complete"] and j["teams"] == ["plays/main.plb", "plays/naive.plb"], "JSON: settings")
    check(len(j["matches"]) == 2 and len(j["pairings"]) == 1, "JSON: matches and pairings")
    for s in j["standings"]:
        check([s["goals_for"], s["goals_against"]] == goals[s["team"]],
              f"JSON: {s['team']}'s goals are not the CSV's sums")
        check(s["played"] == 2 and s["won"] + s["drawn"] + s["lost"] == 2, "JSON: played")
        check(s["points"] == 3 * s["won"] + s["drawn"], "JSON: points")
        check(s["goal_difference"] == s["goals_for"] - s["goals_against"], "JSON: goal difference")
        lo, hi = s["ci95"]
        check(lo <= s["mean_goal_difference"] <= hi, "JSON: the interval misses the mean")
    points = [s["points"] for s in j["standings"]]
    check(points == sorted(points, reverse=True), "JSON: the table is not sorted by points")
    md = (out / "whole" / "league.md").read_text()
    for s in j["standings"]:
        check(f"| {s['team']} | 2 | {s['won']} | {s['drawn']} | {s['lost']} | "
              f"{s['goals_for']} | {s['goals_against']} |" in md, f"Markdown: {s['team']}'s row")

    for k in (1, 2):
        run(*SMALL, "--shard", f"{k}/2", "--out", str(out / f"shard{k}"))
    part = json.loads((out / "shard1" / "league.json").read_text())
    check(not part["complete"] and len(part["matches"]) == 1, "shard 1/2: not one match of two")
    merged = run("merge", str(out / "shard1"), str(out / "shard2"), "--out", str(out / "merged"))
    check((out / "merged" / "league.md").read_text() == md,
          "merge: the merged table is not the whole run's")
    check((out / "merged" / "league.csv").read_text() == (out / "whole" / "league.csv").read_text(),
          "merge: the merged CSV is not the whole run's")
    check(merged.stdout == whole.stdout, "merge: stdout differs from the whole run's")
    twice = run("merge", str(out / "shard1"), str(out / "shard1"), expect=1)
    check("counted twice" in twice.stderr, f"merge: a shard twice is not refused: {twice.stderr}")
    run(*TEAMS, "--matches", "2", "--duration", "20", "--seed", "3", "--shard", "2/2", "--out",
        str(out / "other"))
    mismatched = run("merge", str(out / "shard1"), str(out / "other"), expect=1)
    check("seed 3" in mismatched.stderr, f"merge: other seeds are not refused: {mismatched.stderr}")

    one = run(*SMALL, "--jobs", "1", "--out", str(out / "one"))
    check((out / "one" / "league.csv").read_text() == (out / "whole" / "league.csv").read_text(),
          "--jobs 1 and --jobs 2 give different matches")

    # A team at fixed uniform weights and the realistic simulation: named so in the tables and the
    # JSON, and a realistic shard does not merge with an ideal one.
    fixed = run("--teams", "plays/main.plb:fixed", "plays/naive.plb", "--matches", "2",
                "--duration", "20", "--realism", "--shard", "2/2", "--out", str(out / "fixed"))
    fj = json.loads((out / "fixed" / "league.json").read_text())
    check(fj["realism"] is True and fj["teams"][0] == "plays/main.plb:fixed",
          f"--realism, :fixed: {fj['realism']}, {fj['teams']}")
    check("realistic simulation" in fixed.stdout, f"--realism is not in the table's line:\n{fixed.stdout}")
    check(json.loads((out / "shard1" / "league.json").read_text())["realism"] is False,
          "an ideal league says realism")
    run(*SMALL, "--realism", "--shard", "2/2", "--out", str(out / "realistic"))
    mixed = run("merge", str(out / "shard1"), str(out / "realistic"), expect=1)
    check("realistic" in mixed.stderr, f"merge: ideal with realistic is not refused: {mixed.stderr}")

    missing = run("--teams", "plays/main.plb", "plays/no_such_team.plb", "--duration", "1",
                  expect=2)
    check("no_such_team.plb" in missing.stderr, f"a missing playbook is not named: {missing.stderr}")
    check(not missing.stdout, "a missing playbook still played")
    bad_shard = run(*SMALL, "--shard", "3/2", "--out", str(out / "x"), expect=2)
    check("--shard" in bad_shard.stderr, "a bad --shard does not say so")
    bad_division = run(*SMALL, "--division", "c", expect=2)
    check("--division" in bad_division.stderr, "a bad --division does not say so")
    alone = run("--teams", "plays/main.plb", expect=2)
    check("two teams" in alone.stderr, f"one team is not refused: {alone.stderr}")

print("league CLI:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
