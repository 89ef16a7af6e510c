#!/usr/bin/env python3
"""The replan bar (issue 18) on unseen worlds: C flight code against the C API
(bench/replan/replan_bar.c, 64^3 grids, 32 waypoints).

  bench/replan/run.py BUILD_DIR [--family urban] [--edge 64] [--seeds 12001-12020]
  bench/replan/run.py BUILD_DIR --family movingai [--rows 0:250:40]

Generates the worlds with mpso-worldgen, writes them in the bar program's
text format, runs it, and prints one markdown row per case: replans ok, paths
free by the independent check, median and worst replan / cold time, worst
length / cold length, and the median evaluations of each. With movingai, rows
FIRST, FIRST + STRIDE, ... (COUNT of them) of the A1 map instead
(mpso-replan-a1: the same cases on the core at A1's capacity, one run each).
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile


def seeds(text):
    lo, _, hi = text.partition("-")
    return range(int(lo), int(hi or lo) + 1)


def to_text(world_json, out):
    w = json.load(open(world_json))
    with open(out, "w") as f:
        f.write(" ".join(map(str, w["grid"])) + "\n")
        f.write(" ".join(map(str, w["start"] + w["goal"])) + "\n")
        f.write(f"{len(w['obstacles'])}\n")
        for o in w["obstacles"]:
            f.write(" ".join(map(str, o["min"] + o["max"])) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--family", default="urban")
    ap.add_argument("--edge", default="64")
    ap.add_argument("--seeds", default="12001-12020")
    ap.add_argument("--rows", default="0:250:40", help="movingai: FIRST:STRIDE:COUNT")
    ap.add_argument("--movingai-dir", default=os.path.join(os.path.dirname(__file__), "../../../shared/data/movingai"))
    a = ap.parse_args()
    if a.family == "movingai":
        m = os.path.join(a.movingai_dir, "A1.3dmap")
        cmd = [f"{a.build}/bench/mpso-replan-a1", m, m + ".3dscen"] + a.rows.split(":")
        title = f"Moving AI A1, rows {a.rows} (first:stride:count), mpso-replan-a1 (core, tuned preset, seed 1, one run)"
    else:
        cmd = [f"{a.build}/bench/mpso-replan-bar"] + generate(a)
        title = f"{a.family} {a.edge}^3, seeds {a.seeds}, mpso-replan-bar (C API, tuned preset, seed 1, fastest of 3)"
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0 and not r.stdout:
        sys.exit(r.stderr)
    table(r, title)


def generate(a):
    work = tempfile.mkdtemp(prefix="mpso-replan-")
    worlds = []
    for s in seeds(a.seeds):
        j = os.path.join(work, f"{a.family}{a.edge}-{s}.json")
        subprocess.run([f"{a.build}/port/host/mpso-worldgen", a.family, a.edge, str(s), j], check=True,
                       capture_output=True)
        t = j[:-5] + ".txt"
        to_text(j, t)
        worlds.append(t)
    return worlds


def table(r, title):
    rows = {"A": [], "B": []}
    for line in r.stdout.splitlines():
        kv = dict(re.findall(r"(\w+)=(\S+)", line))
        rows[kv["case"]].append(kv)
    print(title)
    print()
    print("| case | worlds | replans ok | agree (no path, like the cold plan) | free (independent) | "
          "replan / cold time (median / worst) | length / cold (median / worst) | over the length bar | "
          "evaluations replan / cold (median) | ms replan / cold (median) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for case, name, bar in (("A", "A: 7x7x7 box on the path at 55 %", 1.05),
                            ("B", "B: 3x3x3 box far from the path", 1.01)):
        rs = rows[case]
        ok = [x for x in rs if x.get("status") == "ok"]
        agree = [x for x in rs if x.get("status") not in (None, "ok") and x.get("status") == x.get("cold_status")]
        free = [x for x in ok if x.get("free") == "1"]
        t = [float(x["replan_ms"]) / float(x["cold_ms"]) for x in ok if x.get("cold_status") == "ok"]
        ln = [float(x["length"]) / float(x["cold_length"]) for x in ok if x.get("cold_status") == "ok"]
        ev = [int(x["evaluations"]) for x in ok]
        cev = [int(x["cold_evaluations"]) for x in ok]
        if not t:
            print(f"| {name} | {len(rs)} | {len(ok)} | {len(agree)} | {len(free)} | - | - | - | - | - |")
            continue
        over = sum(1 for v in ln if v > bar)
        print(f"| {name} | {len(rs)} | {len(ok)} | {len(agree)} | {len(free)} | "
              f"{statistics.median(t):.3f} / {max(t):.3f} | {statistics.median(ln):.3f} / {max(ln):.3f} | "
              f"{over} over {bar} | {statistics.median(ev):.0f} / {statistics.median(cev):.0f} | "
              f"{statistics.median(float(x['replan_ms']) for x in ok):.3f} / "
              f"{statistics.median(float(x['cold_ms']) for x in ok):.3f} |")
    sys.exit(r.returncode)


if __name__ == "__main__":
    main()
