#!/usr/bin/env python3
"""Issue 20: Division A's main playbook (plays/divisions/main.plb) against the division's naive
(plays/divisions/naive.plb) over 60 seeded matches of `playmaker league --division a` (ends
changed at half time): more goals than naive and at most a quarter of the matches lost. Goals
are about one a match in Division A, so 20 matches cannot tell playbooks apart (the same
playbook went 6 - 10 over seeds 1-20 and 14 - 5 over seeds 21-60); 60 is the smallest sample
this project has found to mean something there.

About 60 full Division A matches (9 s of CPU each, 4-5 minutes on two cores): CTest label
`league`, which tools/test leaves out of the default suite (`ctest -L league` runs it).

Usage: division_a_league_test.py PLAYMAKER_BINARY SOURCE_DIR [MATCHES]
"""
import json
import subprocess
import sys
from pathlib import Path

BIN, SOURCE = sys.argv[1], Path(sys.argv[2])
MATCHES = int(sys.argv[3]) if len(sys.argv) > 3 else 60
MAIN, NAIVE = "plays/divisions/main.plb", "plays/divisions/naive.plb"

p = subprocess.run([BIN, "league", "--division", "a", "--teams", MAIN, NAIVE, "--matches",
                    str(MATCHES), "--jobs", "2", "--json"], capture_output=True, text=True,
                   cwd=SOURCE, timeout=3000)
if p.returncode != 0:
    print(f"FAIL: league exited {p.returncode}\n{p.stderr}")
    sys.exit(1)
row = next(s for s in json.loads(p.stdout)["standings"] if s["team"] == MAIN)
line = (f"{MAIN} vs {NAIVE}, Division A, {MATCHES} matches: {row['goals_for']}-"
        f"{row['goals_against']}, won {row['won']} drawn {row['drawn']} lost {row['lost']}")
print(line)
if not (row["goals_for"] > row["goals_against"] and row["lost"] * 4 <= MATCHES):
    print("FAIL: does not beat naive:", line)
    sys.exit(1)
