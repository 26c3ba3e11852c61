#!/usr/bin/env python3
"""Merge docs/parts/<module>.md into docs/models.md, docs/validation.md, docs/performance.md.

Each part has sections headed '## For docs/<name>.md', <name> one of TARGETS. Their text is
collected per target doc, in the order of ORDER, under a heading per module, between the
markers '<!-- parts:begin -->' and '<!-- parts:end -->' of the target (created if missing).
The hand-written text of each target outside the markers is kept. Other h2 sections of a
part are the module's own reference and are not merged. docs/architecture.md is written by
hand. Run from the repository root.
"""
import os
import re
import sys

ORDER = ["rotor2dof", "physics", "case", "integrators", "signal", "io", "plot", "housing", "sweep",
         "bench", "reliability", "ballbearing", "crb", "railway"]
TITLES = {
    "rotor2dof": "2-DOF rotor, defects, simulation driver, CLI",
    "physics": "Bearings, contact, kinematics, quasi-static loads",
    "case": "Case files and units",
    "integrators": "Integrators and nonlinear analysis",
    "signal": "Signal analysis and diagnosis",
    "io": "Input and output",
    "plot": "Figures and the report",
    "housing": "Housing model with a resonator",
    "sweep": "Sweeps",
    "bench": "Benchmarks",
    "reliability": "Reliability",
    "ballbearing": "High-speed ball bearing (seed 003)",
    "crb": "Cylindrical roller bearing (seed 001)",
    "railway": "Railway axle-box bearing (seed 002)",
}
HEAD = {
    "models.md": "# Models: the equations as implemented, with sources\n\n"
                 "Each section names its source. [V]/[S]/[R]/[I]/[D] tags mean verified,\n"
                 "seed, recalled, inferred, derived. Values without a published source are marked *chosen*.\n",
    "validation.md": "# Validation: each reproduced figure or table beside the paper's\n\n"
                     "Numbers are from the tests named in each section (`ctest`), unless marked as a\n"
                     "reproduction script under examples/ or bench/.\n",
    "performance.md": "# Performance\n\nBenchmarks live in bench/ and are never part of the test suite.\n",
}
TARGETS = sorted(HEAD)
BEGIN, END = "<!-- parts:begin -->", "<!-- parts:end -->"


def sections(text):
    out = {}
    parts = re.split(r"^## For docs/([a-z-]+\.md)\s*$", text, flags=re.M)
    for i in range(1, len(parts), 2):
        body = parts[i + 1]
        body = re.split(r"^## (?!#)", body, flags=re.M)[0]  # stop at the next non-'For' h2
        out.setdefault(parts[i], []).append(body.strip("\n"))
    return out


def main():
    root = "docs"
    names = [n[:-3] for n in os.listdir(os.path.join(root, "parts")) if n.endswith(".md")]
    names.sort(key=lambda n: (ORDER.index(n) if n in ORDER else 99, n))
    collected = {}
    for n in names:
        with open(os.path.join(root, "parts", n + ".md"), encoding="utf-8") as f:
            for tgt, bodies in sections(f.read()).items():
                if tgt not in TARGETS:
                    sys.exit("merge-doc-parts.py: docs/parts/%s.md: section '## For docs/%s': "
                             "not a merged doc; the merged docs are %s (docs/architecture.md "
                             "is written by hand)" % (n, tgt, ", ".join("docs/" + t for t in TARGETS)))
                collected.setdefault(tgt, []).append((n, "\n\n".join(bodies)))
    for tgt, items in collected.items():
        path = os.path.join(root, tgt)
        old = open(path, encoding="utf-8").read() if os.path.exists(path) else HEAD.get(tgt, "# " + tgt + "\n")
        if BEGIN in old:
            pre, rest = old.split(BEGIN, 1)
            post = rest.split(END, 1)[1] if END in rest else ""
        else:
            pre, post = old.rstrip("\n") + "\n\n", "\n"
        body = []
        for n, text in items:
            text = re.sub(r"^(#+) ", lambda m: "#" * max(3, len(m.group(1))) + " ", text, flags=re.M)
            body.append("## " + TITLES.get(n, n) + "\n\n" + text.strip() + "\n")
        with open(path, "w", encoding="utf-8") as f:
            f.write(pre + BEGIN + "\n\n" + "\n".join(body) + "\n" + END + post)
        print("wrote", path, "from", ", ".join(n for n, _ in items))


if __name__ == "__main__":
    sys.exit(main())
