#!/usr/bin/env python3
"""Static worst-case stack of a full plan: gcc -fstack-usage + call-graph sum.

Compiles toolchains/analysis/stack_root.cpp (a full plan of the paper
configuration, Planner<25^3, 10, 8>) with -fcallgraph-info=su, reads the call
graph gcc writes (.ci, VCG format: one node per function with its frame size,
one edge per call), and sums the frames along the deepest chain from
mpso_stack_root. Fails when the graph has a cycle (recursion: the core has
none), an indirect call with no known target, a frame gcc cannot bound, or a
total over --bound. The core's only indirect calls are step()'s phase hooks
(planner.hpp: the lattice's and the replan's phases behind function
pointers, so that a plan without them does not link their code), every one
named *_hook: an indirect call counts as the deepest hook, and one made
inside a hook fails (none is: no hook calls step()).
Calls to functions not defined in the unit (libc, libm) count as 0 bytes and
are listed.

usage: stack_usage.py [--cxx g++] [--bound BYTES] [--flag F ...] [--out DIR]
For a cross target pass its compiler and flags, e.g.
  --cxx arm-none-eabi-g++ --flag=-mcpu=cortex-m4 --flag=-mthumb --flag=-mfloat-abi=hard --flag=-mfpu=fpv4-sp-d16
"""
import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NODE = re.compile(r'node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
SIZE = re.compile(r"(\d+) bytes \(([a-z,]+)\)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cxx", default="g++")
    ap.add_argument("--bound", type=int, default=0, help="fail above this many bytes (0: report only)")
    ap.add_argument("--flag", action="append", default=[], help="extra compiler flag (repeatable)")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "stack"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    src = os.path.join(ROOT, "toolchains", "analysis", "stack_root.cpp")
    obj = os.path.join(args.out, "stack_root.o")
    eigen = "/usr/include/eigen3"
    cmd = [args.cxx, "-std=c++17", "-O3", "-DNDEBUG", "-fno-exceptions", "-fno-rtti", "-isystem", eigen,
           "-DEIGEN_NO_MALLOC", "-DEIGEN_DONT_VECTORIZE", "-DEIGEN_NO_IO", "-ffp-contract=off", "-DMPSO_FP_CONTRACT_OFF",
           "-fno-math-errno",
           "-I" + os.path.join(ROOT, "core", "include"), "-fstack-usage", "-fcallgraph-info=su",
           *args.flag, "-c", src, "-o", obj]
    subprocess.run(cmd, check=True, cwd=args.out)
    ci = os.path.join(args.out, "stack_root.ci")
    if not os.path.exists(ci):  # older gcc names it after the source
        ci = os.path.join(args.out, "stack_root.cpp.ci")
    text = open(ci).read()

    frame, name, kind = {}, {}, {}
    for title, label in NODE.findall(text):
        name[title] = label.split("\\n")[0]
        m = SIZE.search(label)
        if m:
            frame[title] = int(m.group(1))
            kind[title] = m.group(2)
        else:
            frame[title] = 0
            kind[title] = "external"
    calls = {}
    for a, b in EDGE.findall(text):
        calls.setdefault(a, []).append(b)

    roots = [t for t in name if t.endswith(":mpso_stack_root") or t == "mpso_stack_root"]
    if len(roots) != 1:
        print(f"stack: root not found in {ci}")
        return 1
    problems = []
    best = {}
    onpath = set()
    hooks = sorted(t for t in name if "_hook" in t and "indirect" not in t)

    def depth(t, in_hook=False):  # max stack from entering t, and the chain
        key = (t, in_hook)
        if key in best:
            return best[key]
        if "indirect" in t:
            if not hooks:
                problems.append(f"indirect call from the graph at {t}, and no *_hook function")
            if in_hook:
                problems.append(f"an indirect call inside a phase hook ({t})")
            worst, chain = 0, []
            for h in hooks:
                d, ch = depth(h, True)
                if d > worst:
                    worst, chain = d, ch
            best[key] = (worst, chain)
            return best[key]
        if t in onpath:
            problems.append(f"recursion through {name.get(t, t)}")
            return 0, [t]
        onpath.add(t)
        if kind.get(t) == "dynamic":
            problems.append(f"unbounded dynamic frame: {name.get(t, t)}")
        worst, chain = 0, []
        for c in calls.get(t, []):
            d, ch = depth(c, in_hook)
            if d > worst:
                worst, chain = d, ch
        onpath.discard(t)
        best[key] = (frame.get(t, 0) + worst, [t] + chain)
        return best[key]

    total, chain = depth(roots[0])
    if hooks:
        print(f"stack: indirect calls taken as the deepest of {len(hooks)} phase hooks: "
              + ", ".join(re.search(r"(\w+_hook)", name[h]).group(1) for h in hooks))
    print(f"stack: deepest chain from mpso_stack_root ({args.cxx} -O3 {' '.join(args.flag)}):")
    for t in chain:
        print(f"  {frame.get(t, 0):6d}  {kind.get(t, '?'):16s} {name.get(t, t)[:150]}")
    externals = sorted({name[t] for t in name if kind[t] == "external"})
    if externals:
        print("stack: external calls counted as 0 bytes: " + ", ".join(e[:60] for e in externals))
    print(f"stack: worst case {total} bytes" + (f" (bound {args.bound})" if args.bound else ""))
    for p in problems:
        print("stack: " + p)
    if problems or (args.bound and total > args.bound):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
