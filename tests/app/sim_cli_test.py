#!/usr/bin/env python3
"""`playmaker sim --division` and `--robots` from outside (issue 20).

Usage: sim_cli_test.py PLAYMAKER_BINARY
Plays a few simulated seconds of each division and reads the team size back from the JSON
report's rules counts (robot-frames over frames: both teams' robots on the field), checks that
--robots overrides it, that a playbook's `robots` line is checked against the team, and that a
wrong division or one given with --config is refused with a message.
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


def sim(*args, expect=0):
    p = subprocess.run([BIN, "sim", "--duration", "2", *args], capture_output=True, text=True,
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

p = sim("--division", "c", expect=2)
check("--division" in p.stderr and "'c'" in p.stderr, f"--division c: {p.stderr}")
# CLI11: "--config excludes --division", its exit code for excluded options.
p = sim("--division", "b", "--config", "config/playmaker.yaml", expect=108)
check("excludes" in p.stderr, f"--division with --config: {p.stderr}")

print("sim.cli:", "FAILED" if failures else "passed", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
