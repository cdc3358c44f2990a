#!/usr/bin/env python3
"""tools/check_layers.py catches each kind of mistake (CTest `layers.catches_mistakes`).

Builds a small copy of the module layout in a temporary folder, clean first, then with one mistake
at a time, and checks the checker's exit code and that its message names the file and line.
"""

import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHECKER = ROOT / "tools" / "check_layers.py"
MODULES = ["core", "vision", "world", "play", "tactics", "exec", "nav", "motion", "io"]


def make_tree(root):
    previous = []
    for m in MODULES:
        deps = " ".join(f"playmaker_{d}" for d in previous[-1:])
        write(root / f"src/{m}/CMakeLists.txt", f"playmaker_module({m} DEPS {deps} fmt::fmt)\n")
        write(root / f"src/{m}/{m}.cpp", f'#include "playmaker/{m}/{m}.h"\n')
        include = f'#include "playmaker/{previous[-1]}/{previous[-1]}.h"\n' if previous else ""
        write(root / f"include/playmaker/{m}/{m}.h", "#pragma once\n" + include)
        previous.append(m)
    write(root / "sim/CMakeLists.txt", "playmaker_module(sim DEPS playmaker_core box2d::box2d)\n")
    write(root / "sim/simulator.cpp", '#include "playmaker/core/core.h"\n')
    write(root / "sim/render/CMakeLists.txt",
          "target_link_libraries(playmaker_sim_render PUBLIC playmaker_core)\n")
    write(root / "sim/vision/CMakeLists.txt",
          "target_link_libraries(playmaker_sim_vision INTERFACE playmaker_sim_render\n"
          "  playmaker_vision)\n")
    write(root / "include/playmaker/sim_vision/glue.h",
          '#include "playmaker/vision/vision.h"\n#include "playmaker/source_tree.h"\n')


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def check(root):
    run = subprocess.run([sys.executable, str(CHECKER), str(root)], capture_output=True, text=True)
    return run.returncode, run.stdout


def main():
    failures = []
    cases = [0]

    def expect(name, mutate, code, *needles):
        cases[0] += 1
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            make_tree(root)
            mutate(root)
            got, out = check(root)
            missing = [n for n in needles if n not in out]
            if got != code or missing:
                failures.append(f"{name}: exit {got} (wanted {code}), missing {missing}:\n{out}")

    expect("clean tree", lambda r: None, 0, "follow the module order")
    # An include that goes up the order, in a source file and in a public header.
    expect("source includes a later module",
           lambda r: write(r / "src/world/world.cpp", '#include "x.h"\n#include "playmaker/exec/exec.h"\n'),
           1, "src/world/world.cpp:2: error: 'world' includes playmaker/exec/")
    expect("header includes a later module",
           lambda r: write(r / "include/playmaker/nav/nav.h", '#include "playmaker/io/io.h"\n'),
           1, "include/playmaker/nav/nav.h:1: error: 'nav' includes playmaker/io/")
    # An earlier module that the module does not link is not visible either.
    expect("include of an earlier module that is not linked",
           lambda r: (write(r / "src/nav/CMakeLists.txt", "playmaker_module(nav DEPS playmaker_core)\n"),
                      write(r / "src/nav/nav.cpp", '#include "playmaker/world/world.h"\n')),
           1, "src/nav/nav.cpp:1: error: 'nav' includes playmaker/world/")
    expect("simulator includes a strategy module",
           lambda r: write(r / "sim/simulator.cpp", '#include "playmaker/world/world.h"\n'),
           1, "sim/simulator.cpp:1: error: 'sim' includes playmaker/world/")
    expect("renderer pulls in vision",
           lambda r: write(r / "include/playmaker/sim_render/r.h", '#include "playmaker/vision/vision.h"\n'),
           1, "include/playmaker/sim_render/r.h:1: error: 'sim_render' includes playmaker/vision/")
    # A link that goes up the order.
    expect("module links a later one",
           lambda r: write(r / "src/play/CMakeLists.txt",
                           "playmaker_module(play DEPS playmaker_world\n  playmaker_motion)\n"),
           1, "src/play/CMakeLists.txt:2: error: 'play' links playmaker_motion")
    expect("a header includes yaml-cpp",
           lambda r: write(r / "include/playmaker/world/world.h", "#include <yaml-cpp/yaml.h>\n"),
           1, "include/playmaker/world/world.h:1: error: yaml-cpp is included outside")
    expect("config.cpp may include yaml-cpp",
           lambda r: write(r / "src/core/config.cpp", "#include <yaml-cpp/yaml.h>\n"), 0)
    expect("a module folder is missing",
           lambda r: (r / "src/motion/CMakeLists.txt").unlink(),
           1, "module 'motion' has no CMakeLists.txt")

    for failure in failures:
        print("FAIL", failure)
    print(f"check_layers_test: {cases[0] - len(failures)}/{cases[0]} cases as expected")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
