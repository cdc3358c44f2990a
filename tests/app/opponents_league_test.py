#!/usr/bin/env python3
"""Issue 17: every benchmark opponent in plays/opponents/ is a reasonable team, not a strawman:
over 20 seeded matches against plays/naive.plb (`playmaker league`, the ends changed at half
time) it scores more goals than it concedes and wins more matches than it loses. The opponent
that is naive itself (plays/opponents/naive.plb) is left out. Each playbook's comment gives its
numbers; this checks they still hold.

About 80 full matches (4 s of CPU each): CTest label `league`, which tools/test leaves out of
the default suite (`ctest -L league` runs it).

Usage: opponents_league_test.py PLAYMAKER_BINARY SOURCE_DIR [MATCHES]
"""
import json
import subprocess
import sys
from pathlib import Path

BIN, SOURCE = sys.argv[1], Path(sys.argv[2])
MATCHES = sys.argv[3] if len(sys.argv) > 3 else "20"
NAIVE = "plays/naive.plb"
failures = []

opponents = sorted(p for p in (SOURCE / "plays/opponents").glob("*.plb") if p.name != "naive.plb")
if len(opponents) < 4:
    failures.append(f"only {len(opponents)} opponents besides naive in plays/opponents/")

for path in opponents:
    team = f"plays/opponents/{path.name}"
    p = subprocess.run([BIN, "league", "--teams", team, NAIVE, "--matches", MATCHES, "--jobs", "2",
                        "--json"], capture_output=True, text=True, cwd=SOURCE, timeout=1500)
    if p.returncode != 0:
        failures.append(f"{team}: league exited {p.returncode}\n{p.stderr}")
        continue
    row = next(s for s in json.loads(p.stdout)["standings"] if s["team"] == team)
    line = (f"{team} vs {NAIVE}: {row['goals_for']}-{row['goals_against']}, won {row['won']} "
            f"drawn {row['drawn']} lost {row['lost']}")
    print(line)
    if not (row["goals_for"] > row["goals_against"] and row["won"] > row["lost"]):
        failures.append(f"does not beat naive: {line}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
