#!/usr/bin/env python3
"""Issue 20: Division A's main playbook (plays/divisions/main.plb) against the division's naive
(plays/divisions/naive.plb) over 240 seeded matches of `playmaker league --division a` (ends
changed at half time): more goals than naive, at most a quarter of the matches lost, and the
mean goal difference's 95 % interval above zero. Goals are under one a match in Division A, so
20 or even 60 matches cannot tell playbooks apart (a playbook of session 17 went 7 - 6 over
seeds 1-20, 26 - 18 over 1-60 and 31 - 43 over 121-240); 240 is the sample at which a win of a
sixth of a goal a match comes out of the noise (today +0.17 +- 0.11).

240 full Division A matches (9 s of CPU each, about 19 minutes on two cores): CTest label
`league`, which tools/test leaves out of the default suite (`ctest -L league` runs it).

Usage: division_a_league_test.py PLAYMAKER_BINARY SOURCE_DIR [MATCHES]
"""
import json
import subprocess
import sys
from pathlib import Path

BIN, SOURCE = sys.argv[1], Path(sys.argv[2])
MATCHES = int(sys.argv[3]) if len(sys.argv) > 3 else 240
MAIN, NAIVE = "plays/divisions/main.plb", "plays/divisions/naive.plb"

p = subprocess.run([BIN, "league", "--division", "a", "--teams", MAIN, NAIVE, "--matches",
                    str(MATCHES), "--jobs", "2", "--json"], capture_output=True, text=True,
                   cwd=SOURCE, timeout=3000)
if p.returncode != 0:
    print(f"FAIL: league exited {p.returncode}\n{p.stderr}")
    sys.exit(1)
row = next(s for s in json.loads(p.stdout)["standings"] if s["team"] == MAIN)
line = (f"{MAIN} vs {NAIVE}, Division A, {MATCHES} matches: {row['goals_for']}-"
        f"{row['goals_against']}, won {row['won']} drawn {row['drawn']} lost {row['lost']}, "
        f"goal difference a match {row['mean_goal_difference']:+.3f} (95 % "
        f"{row['ci95'][0]:+.3f} to {row['ci95'][1]:+.3f})")
print(line)
if not (row["goals_for"] > row["goals_against"] and row["lost"] * 4 <= MATCHES and
        row["ci95"][0] > 0.0):
    print("FAIL: does not beat naive:", line)
    sys.exit(1)
