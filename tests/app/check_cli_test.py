#!/usr/bin/env python3
"""`playmaker check` from outside: `--field FILE` warns (file:line:col: warning:) where a play's
absolute coordinate is off that field or in a defense area, without changing the exit code; and
without --field, check prints what it always printed.

Usage: check_cli_test.py PLAYMAKER_BINARY SOURCE_DIR
"""
import re
import subprocess
import sys
import tempfile
from pathlib import Path

BIN, SRC = sys.argv[1], Path(sys.argv[2])
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args, expect=0):
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=120)
    check(p.returncode == expect, f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


fixture = SRC / "tests/app/check_field/field_lint.ply"
div_b = SRC / "config/fields/div_b.yaml"

# Without --field: the summary alone, on stdout, as before.
plain = run("check", str(SRC / "plays"))
check(re.fullmatch(r"checked \d+ plays and \d+ playbooks: no errors\n", plain.stdout) is not None,
      f"check plays/: {plain.stdout!r}")
check(plain.stderr == "", f"check plays/ wrote to stderr: {plain.stderr!r}")
fixture_plain = run("check", str(fixture))
check(fixture_plain.stdout == "checked 1 play and 0 playbooks: no errors\n" and
      fixture_plain.stderr == "", f"the fixture without --field: {fixture_plain.stdout!r} {fixture_plain.stderr!r}")

# With --field: three warnings at their line and column, exit code 0.
lint = run("check", "--field", str(div_b), str(fixture))
expected = [
    f"{fixture}:3:11: warning: 'position' coordinate (5.000, 0.000) m is outside the field: "
    "ssl-div-b is 9 x 6 m with 0.3 m beyond the lines",
    f"{fixture}:5:11: warning: 'position' coordinate (3.700, 0.000) m is inside their defense area "
    "on ssl-div-b: no robot of ours may go there",
    f"{fixture}:7:11: warning: 'position' coordinate (reflected by its side letter) (1.000, 3.500) m "
    "is outside the field: ssl-div-b is 9 x 6 m with 0.3 m beyond the lines",
    f"{fixture}:11:20: warning: 'position_for_pass' region (-3.600, 0.100) m is inside our defense "
    "area on ssl-div-b: only the goalie may go there",
]
got = lint.stderr.splitlines()
check(got == expected, "warnings:\n" + "\n".join(got))
check(lint.stdout == "checked 1 play and 0 playbooks: no errors on ssl-div-b: 4 warnings\n",
      f"summary: {lint.stdout!r}")

# The shipped plays on the 2002 field they were written for: no warning.
shipped = run("check", "--field", str(SRC / "config/fields/f180_2002.yaml"), str(SRC / "plays"))
check(" warning:" not in shipped.stderr, f"2002 plays on the 2002 field:\n{shipped.stderr}")

# A bad field file is an error naming it.
with tempfile.TemporaryDirectory() as tmp:
    bad = Path(tmp) / "bad.yaml"
    bad.write_text("length_m: -3\n")
    p = run("check", "--field", str(bad), str(fixture), expect=1)
    check(str(bad) in p.stderr and "error" in p.stderr, f"bad field: {p.stderr!r}")
    p = run("check", "--field", str(Path(tmp) / "missing.yaml"), str(fixture), expect=1)
    check("missing.yaml" in p.stderr, f"missing field: {p.stderr!r}")

if failures:
    sys.exit(1)
print("ok")
