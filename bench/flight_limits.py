#!/usr/bin/env python3
"""Flight limits on held-out worlds: mpso-plan against the exhaustive lattice
reference (check_flyable) and against its own limit-free path.

  bench/flight_limits.py BUILD_DIR [--limits 40,30,75] [--radius CELLS] [--seeds 9001-9050]
                         [--families walls:64,urban:64,...] [--world FILE ...]

Per world: mpso-plan with the limits (tuned preset, seed 1, --json), the
independent validator on a returned path, check_flyable (the reference's
verdict and length, and both times), and mpso-plan without limits for the
length ratio. Prints one markdown row per family: solved, not_flyable,
flyable_undecided, reference disagreements, median and worst length against
the lattice path and against the limit-free path, median plan time and the
median ratio of plan time to the reference's. With --radius (a fixed wing's
turn radius, cells) the reference, which knows no radius, still says whether
a path within the angle limits exists: an upper bound, so "disagree" counts
only a proof or an "ok" it contradicts, and the validator checks the radius.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def plan(build, world, extra):
    r = run([f"{build}/port/host/mpso-plan", world, "--json", "--seed", "1"] + extra)
    try:
        return r.returncode, json.loads(r.stdout)
    except json.JSONDecodeError:
        return r.returncode, {"status": "error: " + r.stderr.strip()}


def one_world(build, world, limits, work, radius, reference=True):
    c, d, t = limits.split(",")
    extra = ["--min-turn-radius", str(radius)] if radius > 0 else []
    rc, res = plan(build, world, ["--max-climb", c, "--max-descent", d, "--max-turn", t] + extra)
    out = os.path.join(work, os.path.basename(world) + ".limits.json")
    with open(out, "w") as f:
        json.dump(res, f)
    row = {"status": res.get("status"), "length": res.get("length"), "ms": res.get("timings", {}).get("plan_ms", 0.0)}
    if rc == 0:
        v = run([f"{build}/host_tests/frontend/validate_result", world, out, "--limits", limits]
                + (["--radius", str(radius)] if radius > 0 else []))
        row["valid"] = v.returncode == 0
    if not reference:
        row.update(ref_found=False, ref_length=0.0, ref_s=0.0, agrees=True, longer=False)
        _, free = plan(build, world, [])
        row["free_length"] = free.get("length")
        return row
    ref = run([f"{build}/host_tests/frontend/check_flyable", world, out, "--limits", limits])
    m = re.search(r"reference: (found|none) ([0-9.]+) \((\d+) states, ([0-9.]+) s\)", ref.stdout)
    row["ref_found"] = m.group(1) == "found"
    row["ref_length"] = float(m.group(2))
    row["ref_s"] = float(m.group(4))
    row["agrees"] = ref.returncode == 0 or "longer than the lattice path" in ref.stdout
    if radius > 0:  # the radius may rule out every lattice path: only a false proof or a false "ok" disagrees
        row["agrees"] = not ((not row["ref_found"] and row["status"] == "ok") or
                             (row["ref_found"] and row["status"] == "not_flyable"))
    row["longer"] = "longer than the lattice path" in ref.stdout
    _, free = plan(build, world, [])
    row["free_length"] = free.get("length")
    return row


def summary(name, rows):
    solved = [r for r in rows if r["status"] == "ok"]
    flyable = [r for r in rows if r["ref_found"]]
    vs_ref = [r["length"] / r["ref_length"] for r in solved if r["ref_found"]]
    vs_free = [r["length"] / r["free_length"] for r in solved if r["free_length"]]
    ratio = [r["ms"] / 1000.0 / r["ref_s"] for r in solved if r["ref_s"] > 0]
    med = lambda v: f"{statistics.median(v):.3f}" if v else "-"
    worst = lambda v: f"{max(v):.3f}" if v else "-"
    return (f"| {name} | {len(rows)} | {len(flyable)} | {len(solved)} | "
            f"{sum(r['status'] == 'not_flyable' for r in rows)} | {sum(r['status'] == 'flyable_undecided' for r in rows)} | "
            f"{sum(not r['agrees'] for r in rows)} | {sum(r.get('valid') is False for r in rows)} | "
            f"{med(vs_ref)} / {worst(vs_ref)} | {med(vs_free)} | {med([r['ms'] for r in solved])} | "
            f"{med(ratio)} / {worst(ratio)} |")


def seeds(text):
    lo, _, hi = text.partition("-")
    return range(int(lo), int(hi or lo) + 1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--limits", default="40,30,75")
    ap.add_argument("--radius", type=float, default=0.0)
    ap.add_argument("--no-reference", action="store_true",
                    help="skip the exhaustive reference (its 5x5x5 block cannot climb under 19.47 degrees)")
    ap.add_argument("--seeds", default="9001-9010")
    ap.add_argument("--families", default="walls:25,urban:25,slabs:25,walls:64,urban:64,slabs:64")
    ap.add_argument("--world", action="append", default=[])
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="mpso-limits-")
    radius = f", turn radius {a.radius:g} cells" if a.radius > 0 else ""
    print(f"limits {a.limits} (climb, descent, turn){radius}, tuned preset, seed 1; worlds: seeds {a.seeds}")
    print()
    print("| worlds | n | flyable (reference) | solved | not_flyable | undecided | disagree | invalid |"
          " length / lattice path (median / worst) | length / limit-free | plan ms (median) |"
          " plan / reference time (median / worst) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for fam in a.families.split(","):
        kind, edge = fam.split(":")
        rows = []
        for s in seeds(a.seeds):
            w = os.path.join(work, f"{kind}-{edge}-{s}.json")
            run([f"{a.build}/port/host/mpso-worldgen", kind, edge, str(s), w])
            rows.append(one_world(a.build, w, a.limits, work, a.radius, not a.no_reference))
        print(summary(f"{kind} {edge}^3", rows), flush=True)
    for w in a.world:
        rows = [one_world(a.build, w, a.limits, work, a.radius, not a.no_reference)]
        print(summary(os.path.basename(w), rows), flush=True)


if __name__ == "__main__":
    sys.exit(main())
