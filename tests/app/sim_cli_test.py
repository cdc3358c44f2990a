#!/usr/bin/env python3
"""`playmaker sim --division` and `--robots` from outside (issue 20).

Usage: sim_cli_test.py PLAYMAKER_BINARY
Plays a few simulated seconds of each division and reads the team size back from the JSON
report's rules counts (robot-frames over frames: both teams' robots on the field), checks that
--robots overrides it, that a playbook's `robots` line is checked against the team, that a team
given as FILE:fixed keeps its weights at 1, and that a wrong division or one given with --config is
refused with a message.
"""
import json
import subprocess
import sys
from pathlib import Path

BIN = sys.argv[1]
SOURCE = Path(__file__).resolve().parents[2]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def sim(*args, expect=0, duration="2"):
    p = subprocess.run([BIN, "sim", "--duration", duration, *args], capture_output=True, text=True,
                       timeout=600, cwd=SOURCE)
    check(p.returncode == expect, f"sim {' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


def robots_on_field(*args):
    p = sim("--json", *args)
    if p.returncode != 0:
        return None
    rules = json.loads(p.stdout)["rules"]
    return rules["robot_frames"] / max(1, rules["frames"])


for division, robots in (("2002", 5), ("b", 6), ("a", 11)):
    n = robots_on_field("--division", division)
    check(n == 2 * robots, f"--division {division}: {n} robots on the field, expected {2 * robots}")
n = robots_on_field("--division", "b", "--robots", "3")
check(n == 6, f"--division b --robots 3: {n} robots on the field, expected 6")

# The division playbook says `robots 6-11`: on the 2002 field's five a side that is a warning.
p = sim("--blue", "plays/divisions/main.plb")
check("its plays are for 6-11 robots" in p.stderr, f"no team-size warning: {p.stderr}")
p = sim("--division", "b")
check("its plays are for" not in p.stderr, f"a warning for the division's own playbook: {p.stderr}")

# FILE:fixed (issue 17's control for adaptation): that team's weights stay 1 over a minute in which
# the other team's, from the same playbook, move.
p = sim("--json", "--blue", "plays/main.plb:fixed", "--yellow", "plays/main.plb", duration="60")
if p.returncode == 0:
    plays = json.loads(p.stdout)["plays"]
    check(plays["blue"]["playbook"] == "main.plb:fixed", f"blue is {plays['blue']['playbook']}")
    check(all(q["weight"] == 1.0 for q in plays["blue"]["plays"]),
          f"main.plb:fixed: a weight moved: {[q['weight'] for q in plays['blue']['plays']]}")
    check(sum(q["selections"] for q in plays["blue"]["plays"]) > 0, "main.plb:fixed chose no play")
    check(any(q["weight"] != 1.0 for q in plays["yellow"]["plays"]),
          "main.plb (adapting): no weight moved in a minute")

p = sim("--division", "c", expect=2)
check("--division" in p.stderr and "'c'" in p.stderr, f"--division c: {p.stderr}")
# CLI11: "--config excludes --division", its exit code for excluded options.
p = sim("--division", "b", "--config", "config/playmaker.yaml", expect=108)
check("excludes" in p.stderr, f"--division with --config: {p.stderr}")

print("sim.cli:", "FAILED" if failures else "passed", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
