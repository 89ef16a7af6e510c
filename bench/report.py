#!/usr/bin/env python3
"""Turns mpso-bench's CSV files into bench/results/report.md and SVG plots.

Standard library only (no matplotlib on the build machines): the plots are
written as SVG by hand. Usage: report.py RESULTS_DIR [--machine FILE]
"""
import csv
import math
import os
import statistics
import subprocess
import sys
from collections import defaultdict

PLANNER_ORDER = ["thetastar", "astar", "mpso-tuned", "mpso-paper", "pso-plain",
                 "ompl-rrtconnect", "ompl-rrtstar", "ompl-informedrrtstar", "ompl-bitstar"]
OMPL = [p for p in PLANNER_ORDER if p.startswith("ompl-")]


def load(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def num(r, k):
    return float(r[k])


def group_key(r):
    """Family with its size, e.g. urban-64; paper, movingai and sealed alone."""
    fam = r["family"]
    if fam in ("urban", "walls", "sealed", "scaling"):
        return "%s-%s" % (fam, r["edge"])
    return fam


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return ("%%.%df" % digits) % v


def fmt_bytes(b):
    if b is None:
        return "–"
    for unit in ("B", "KiB", "MiB", "GiB"):
        if abs(b) < 1024 or unit == "GiB":
            return ("%.0f %s" % (b, unit)) if unit == "B" else ("%.1f %s" % (b, unit))
        b /= 1024.0


def fmt_ms(v):
    if v is None:
        return "–"
    return "%.3g" % v


def sort_groups(keys):
    order = {"paper": 0, "urban": 1, "walls": 2, "sealed": 3, "movingai": 4, "scaling": 5}

    def k(g):
        fam, _, edge = g.partition("-")
        return (order.get(fam, 9), int(edge) if edge.isdigit() else 0)
    return sorted(keys, key=k)


# --- statistics ------------------------------------------------------------

def summarise(rows):
    """rows: runs of one planner in one group (final results, budget 0 or one budget)."""
    n = len(rows)
    ok = [r for r in rows if r["valid"] == "1"]
    ratios = [num(r, "length") / num(r, "theta") for r in ok if num(r, "theta") > 0]
    return {
        "n": n,
        "returned": sum(1 for r in rows if r["returned"] == "1"),
        "success": len(ok),
        "mean": statistics.mean(ratios) if ratios else None,
        "worst": max(ratios) if ratios else None,
        "evals": statistics.median([num(r, "evals") for r in rows]) if rows else None,
        "time": statistics.median([num(r, "time_ms") for r in rows]) if rows else None,
        "cpu": statistics.median([num(r, "cpu_ms") for r in rows if r.get("cpu_ms") not in ("", None)])
        if any(r.get("cpu_ms") not in ("", None) for r in rows) else None,
        "mem": statistics.median([num(r, "mem_bytes") for r in rows]) if rows else None,
        "mem_kind": rows[0]["mem_kind"] if rows else "",
    }


# --- SVG -------------------------------------------------------------------

COLOURS = {"mpso-tuned": "#d62728", "mpso-paper": "#ff7f0e", "pso-plain": "#bcbd22", "astar": "#1f77b4",
           "thetastar": "#17becf", "ompl-rrtconnect": "#2ca02c", "ompl-rrtstar": "#9467bd",
           "ompl-informedrrtstar": "#8c564b", "ompl-bitstar": "#e377c2"}


def svg_line_chart(path, title, xlabel, ylabel, series, logx=False, logy=False, hline=None):
    """series: list of (name, [(x, y), ...]). Writes a self-contained SVG."""
    W, H, L, R, T, B = 760, 460, 80, 200, 40, 60
    pts = [(x, y) for _, s in series for x, y in s if y is not None and y > 0 and x > 0]
    if not pts:
        return False
    tx = (lambda v: math.log10(v)) if logx else (lambda v: v)
    ty = (lambda v: math.log10(v)) if logy else (lambda v: v)
    xs = [tx(x) for x, _ in pts]
    ys = [ty(y) for _, y in pts]
    if hline is not None:
        ys.append(ty(hline))
    x0, x1 = min(xs), max(xs)
    y0, y1 = min(ys), max(ys)
    if logy:
        y0, y1 = math.floor(y0), math.ceil(y1)
    else:
        pad = 0.05 * (y1 - y0 or 1.0)
        y0, y1 = y0 - pad, y1 + pad
    if logx:
        x0, x1 = x0 - 0.05, x1 + 0.05
    if x1 == x0:
        x1 = x0 + 1
    if y1 == y0:
        y1 = y0 + 1

    def px(v):
        return L + (tx(v) - x0) / (x1 - x0) * (W - L - R)

    def py(v):
        return T + (1 - (ty(v) - y0) / (y1 - y0)) * (H - T - B)
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="13">' % (W, H),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="24" font-size="16" font-weight="bold">%s</text>' % (L, title)]
    # axes and ticks
    out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, H - B, W - R, H - B))
    out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, T, L, H - B))
    xt = sorted(set(x for _, s in series for x, _ in s))
    for x in xt:
        X = px(x)
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (X, T, X, H - B))
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%g</text>' % (X, H - B + 18, x))
    if logy:
        for e in range(int(y0), int(y1) + 1):
            Y = py(10 ** e)
            out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (L, Y, W - R, Y))
            out.append('<text x="%d" y="%.1f" text-anchor="end">%s</text>' % (L - 6, Y + 4, tick_label(10 ** e)))
    else:
        for i in range(6):
            v = y0 + (y1 - y0) * i / 5
            Y = py(v)
            out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (L, Y, W - R, Y))
            out.append('<text x="%d" y="%.1f" text-anchor="end">%.3g</text>' % (L - 6, Y + 4, v))
    if hline is not None:
        Y = py(hline)
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="black" stroke-dasharray="5,4"/>' % (L, Y, W - R, Y))
    out.append('<text x="%d" y="%d" text-anchor="middle">%s</text>' % ((L + W - R) // 2, H - 16, xlabel))
    out.append('<text x="18" y="%d" text-anchor="middle" transform="rotate(-90 18 %d)">%s</text>' % ((T + H - B) // 2, (T + H - B) // 2, ylabel))
    for i, (name, s) in enumerate(series):
        s = [(x, y) for x, y in s if y is not None and y > 0 and x > 0]
        if not s:
            continue
        c = COLOURS.get(name.split(" ")[0], "#444")
        dash = ' stroke-dasharray="6,3"' if "(" in name else ""
        d = " ".join("%s%.1f,%.1f" % ("M" if j == 0 else "L", px(x), py(y)) for j, (x, y) in enumerate(s))
        out.append('<path d="%s" fill="none" stroke="%s" stroke-width="2"%s/>' % (d, c, dash))
        for x, y in s:
            out.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (px(x), py(y), c))
        ly = T + 10 + 20 * i
        out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"%s/>' % (W - R + 10, ly, W - R + 35, ly, c, dash))
        out.append('<text x="%d" y="%d">%s</text>' % (W - R + 40, ly + 4, name))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    return True


def tick_label(v):
    if v >= 1e9:
        return "%gG" % (v / 1e9)
    if v >= 1e6:
        return "%gM" % (v / 1e6)
    if v >= 1e3:
        return "%gk" % (v / 1e3)
    return "%g" % v


# --- report ----------------------------------------------------------------

def main():
    res = sys.argv[1] if len(sys.argv) > 1 else "bench/results"
    runs = load(os.path.join(res, "runs.csv"))
    anytime = load(os.path.join(res, "anytime.csv"))
    memory = load(os.path.join(res, "memory.csv"))
    final = [r for r in runs if float(r["budget_ms"]) == 0.0]
    budgets = sorted(set(float(r["budget_ms"]) for r in runs if float(r["budget_ms"]) > 0))
    top_budget = budgets[-1] if budgets else None

    by = defaultdict(list)  # (group, planner) -> final rows; OMPL: its top budget
    for r in runs:
        b = float(r["budget_ms"])
        if r["planner"].startswith("ompl-"):
            if b == top_budget:
                by[(group_key(r), r["planner"])].append(r)
        elif b == 0.0:
            by[(group_key(r), r["planner"])].append(r)
    groups = sort_groups(set(g for g, _ in by))
    planners = [p for p in PLANNER_ORDER if any(p == q for _, q in by)]

    md = []
    md.append("# MPSO benchmark report\n")
    md.append(machine_block(res))
    md.append("Generated by `bash bench/run.sh` (mpso-bench, then bench/report.py) from the CSV files next to this "
              "report. Every path a planner returns is checked by the harness itself: it must start at S, end at D, "
              "lie on the 1/256 lattice and every segment must pass `mpso::segment_free` on the core's grid. "
              "*Success* counts only paths that pass. Lengths are relative to Theta* on the same world "
              "(below 1 means shorter than Theta*, which is any-angle but not optimal). OMPL rows are the planners' "
              "raw paths (no OMPL path simplification) after a %s ms budget; the MPSO rows run to their own stop "
              "(convergence or iteration cap). Evaluations: fitness evaluations for MPSO/PSO, segment tests for "
              "A*/Theta*, state+motion validity calls for OMPL. Memory: *static* = `sizeof(Planner)` plus an exact-fit "
              "bit grid (the whole footprint of the core: no heap); *counted* = peak bytes of the search's own arrays plus "
              "its bit grid; OMPL memory is in the memory table (peak RSS growth of a child process). Times are medians of "
              "repeats (long runs timed once) on a shared 2-core machine while other engineers were building: "
              "treat them as ±30%%.\n" % fmt(top_budget, 0))

    # headline table
    md.append("## Headline: every planner on every family\n")
    md.append("| family | planner | success | length / Theta* mean | worst | evaluations (median) | wall ms (median) | CPU ms (median) | memory |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    for g in groups:
        if g.startswith("scaling"):
            continue
        for p in planners:
            rows = by.get((g, p))
            if not rows:
                continue
            s = summarise(rows)
            if g.startswith("sealed"):
                succ = "%d/%d said no path" % (s["n"] - s["returned"], s["n"])
            else:
                succ = "%d/%d" % (s["success"], s["n"])
            mem = "%s %s" % (fmt_bytes(s["mem"]), s["mem_kind"]) if s["mem_kind"] != "rss" else "see memory table"
            md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                g, p, succ, fmt(s["mean"]), fmt(s["worst"]), "%.0f" % s["evals"], fmt_ms(s["time"]), fmt_ms(s["cpu"]), mem))
    md.append("")

    # paper vs tuned
    md.append("## MPSO presets: paper vs tuned (and plain PSO)\n")
    md.append("| family | preset | success | length / Theta* mean | worst | evaluations median | mean | iterations median |")
    md.append("|---|---|---|---|---|---|---|---|")
    for g in groups:
        if g.startswith("sealed"):
            continue
        for p in ("mpso-paper", "mpso-tuned", "pso-plain"):
            rows = by.get((g, p))
            if not rows:
                continue
            s = summarise(rows)
            ev = [num(r, "evals") for r in rows]
            it = [num(r, "iterations") for r in rows]
            md.append("| %s | %s | %d/%d | %s | %s | %.0f | %.0f | %.0f |" % (
                g, p, s["success"], s["n"], fmt(s["mean"]), fmt(s["worst"]), statistics.median(ev),
                statistics.mean(ev), statistics.median(it)))
    md.append("")

    # equal wall time
    if budgets:
        md.append("## Equal wall time: MPSO against OMPL\n")
        md.append("MPSO at a budget is the best feasible gbest of a traced run at that wall time (one evaluation per "
                  "step, timing each improvement); it may have stopped earlier by itself. Mean and worst length / Theta* "
                  "are over the worlds that planner solved within the budget.\n")
        md.append("| family | budget ms | " + " | ".join(["mpso-tuned", "mpso-paper"] + OMPL) + " |")
        md.append("|---|---|" + "---|" * (2 + len(OMPL)))
        eq = defaultdict(list)
        for r in runs:
            if float(r["budget_ms"]) > 0:
                eq[(group_key(r), float(r["budget_ms"]), r["planner"])].append(r)
        for g in groups:
            if g.startswith("sealed") or g.startswith("scaling"):
                continue
            for b in budgets:
                cells = []
                for p in ["mpso-tuned", "mpso-paper"] + OMPL:
                    rows = eq.get((g, b, p))
                    if not rows:
                        cells.append("–")
                        continue
                    s = summarise(rows)
                    cells.append("%d/%d, %s (%s)" % (s["success"], s["n"], fmt(s["mean"]), fmt(s["worst"])))
                md.append("| %s | %g | %s |" % (g, b, " | ".join(cells)))
        md.append("")
        md.append("Cells: solved/worlds, mean (worst) length / Theta*.\n")
        if anytime:
            md.append("### Time for MPSO to reach the best OMPL length of the %g ms budget\n" % top_budget)
            md.append("| family | preset | worlds with an OMPL path | MPSO reached it | within %g ms (10x sooner) | median time ms |" % (top_budget / 10))
            md.append("|---|---|---|---|---|---|")
            ag = defaultdict(list)
            for r in anytime:
                ag[(group_key(r), r["planner"])].append(r)
            for g in groups:
                for p in ("mpso-tuned", "mpso-paper"):
                    rows = [r for r in ag.get((g, p), []) if float(r["ompl_best"]) > 0]
                    if not ag.get((g, p)):
                        continue
                    reached = [float(r["mpso_time_to_ompl_best_ms"]) for r in rows if float(r["mpso_time_to_ompl_best_ms"]) >= 0]
                    fast = sum(1 for t in reached if t <= top_budget / 10)
                    md.append("| %s | %s | %d | %d | %d | %s |" % (g, p, len(rows), len(reached), fast,
                                                                   fmt_ms(statistics.median(reached)) if reached else "–"))
            md.append("")

    # Moving AI
    mai = [r for r in final if r["family"] == "movingai"]
    if mai:
        md.append("## Moving AI A1 (%d sampled rows)\n" % len({r["world"] for r in mai}))
        buckets = [(0, 50), (50, 100), (100, 200), (200, 400), (400, 10000)]
        astar_rows = [r for r in mai if r["planner"] == "astar"]
        exact = sum(1 for r in astar_rows if r["valid"] == "1" and abs(num(r, "length") - num(r, "optimum")) <= 1e-6 * num(r, "optimum"))
        md.append("A* reproduces the listed optimum (within 1e-6 relative) on **%d of %d** sampled rows.\n" % (exact, len(astar_rows)))
        md.append("| optimal length | rows | planner | success | length / listed optimum median | mean | worst | time ms median |")
        md.append("|---|---|---|---|---|---|---|---|")
        mai_all = mai + [r for r in runs if r["family"] == "movingai" and r["planner"].startswith("ompl-") and float(r["budget_ms"]) == top_budget]
        for lo, hi in buckets:
            for p in planners:
                rows = [r for r in mai_all if r["planner"] == p and lo < num(r, "optimum") <= hi]
                if not rows:
                    continue
                ok = [num(r, "length") / num(r, "optimum") for r in rows if r["valid"] == "1"]
                md.append("| (%d, %d] | %d | %s | %d/%d | %s | %s | %s | %s |" % (
                    lo, hi, len(rows), p, len(ok), len(rows), fmt(statistics.median(ok)) if ok else "–",
                    fmt(statistics.mean(ok)) if ok else "–", fmt(max(ok)) if ok else "–",
                    fmt_ms(statistics.median([num(r, "time_ms") for r in rows]))))
        md.append("")

    # scaling
    sc = [r for r in final if r["family"] == "scaling"]
    if sc:
        md.append("## Scaling: time and memory against grid edge (urban worlds)\n")
        md.append("![time](scaling_time.svg)\n\n![memory](scaling_memory.svg)\n")
        edges = sorted({int(r["edge"]) for r in sc})
        md.append("| edge | cells | planner | success | length / Theta* | wall ms | CPU ms | memory (median) | peak RSS growth |")
        md.append("|---|---|---|---|---|---|---|---|---|")
        memmap = {(int(m["edge"]), m["planner"]): int(m["rss_growth_bytes"]) for m in memory if m["family"] == "scaling"}
        tser = defaultdict(list)
        mser = defaultdict(list)
        for e in edges:
            for p in ("mpso-tuned", "astar", "thetastar"):
                rows = [r for r in sc if int(r["edge"]) == e and r["planner"] == p]
                if not rows:
                    continue
                s = summarise(rows)
                md.append("| %d | %d | %s | %d/%d | %s | %s | %s | %s %s | %s |" % (
                    e, e ** 3, p, s["success"], s["n"], fmt(s["mean"]), fmt_ms(s["time"]), fmt_ms(s["cpu"]),
                    fmt_bytes(s["mem"]), s["mem_kind"], fmt_bytes(memmap.get((e, p)))))
                tser[p].append((e, s["cpu"] if s["cpu"] is not None else s["time"]))
                mser[p + " (counted)" if p != "mpso-tuned" else p + " (static)"].append((e, s["mem"]))
        md.append("")
        svg_line_chart(os.path.join(res, "scaling_time.svg"), "Planning time vs grid edge (urban worlds)",
                       "grid edge (cells)", "CPU time per plan (ms, log)", [(p, s) for p, s in tser.items()], logx=True, logy=True)
        svg_line_chart(os.path.join(res, "scaling_memory.svg"), "Memory vs grid edge (urban worlds)",
                       "grid edge (cells)", "bytes (log)", [(p, s) for p, s in mser.items()], logx=True, logy=True)
        # crossover: the smallest edge from which A* needs more than MPSO at every measured edge
        cross = None
        for e in reversed(edges):
            m = [num(r, "mem_bytes") for r in sc if int(r["edge"]) == e and r["planner"] == "mpso-tuned"]
            a = [num(r, "mem_bytes") for r in sc if int(r["edge"]) == e and r["planner"] == "astar"]
            if not (m and a and statistics.median(a) > statistics.median(m)):
                break
            cross = e
        # With the guide scratch lent, MPSO's static bytes are the grid plus three planes of its size.
        planner = min(num(r, "mem_bytes") - 4 * math.ceil(int(r["edge"]) ** 3 / 8) for r in sc if r["planner"] == "mpso-tuned")
        md.append("Memory: MPSO's footprint is the bit grid (edge^3 / 8 bytes), the guide scratch (three planes of the "
                  "same size) and a constant planner (%s); the grid searches hold per-cell search state for every cell "
                  "they touch. %s\n"
                  % (fmt_bytes(planner),
                     "A* needs more memory than MPSO at every measured edge from %s on." % cross if cross is not None
                     else "A* does not need more memory than MPSO at the largest measured edge."))

    if memory:
        md.append("## Memory: peak resident growth of one run in a child process\n")
        md.append("Measured as VmHWM after the run minus VmRSS before it (peak reset through /proc/self/clear_refs), "
                  "minus the growth of an empty child. The grid itself is loaded before the fork and not counted; "
                  "the core planner's static footprint is in the last column.\n")
        md.append("| family | edge | planner | peak RSS growth | static footprint |")
        md.append("|---|---|---|---|---|")
        for m in memory:
            if m["family"] == "scaling":
                continue
            md.append("| %s | %s | %s | %s | %s |" % (m["family"], m["edge"], m["planner"], fmt_bytes(int(m["rss_growth_bytes"])),
                                                    fmt_bytes(int(m["static_bytes"])) if int(m["static_bytes"]) else "–"))
        md.append("")

    # anytime plot: mean length ratio vs budget for urban-64 (or the first urban group)
    ug = [g for g in groups if g.startswith("urban")]
    if budgets and ug:
        g = "urban-64" if "urban-64" in ug else ug[0]
        ser = []
        for p in ["mpso-tuned", "mpso-paper"] + OMPL:
            pts = []
            for b in budgets:
                rows = [r for r in runs if group_key(r) == g and r["planner"] == p and float(r["budget_ms"]) == b]
                s = summarise(rows) if rows else None
                pts.append((b, s["mean"] if s else None))
            ser.append((p, pts))
        if svg_line_chart(os.path.join(res, "equal_time_%s.svg" % g), "Length / Theta* at equal wall time (%s, solved worlds)" % g,
                          "budget (ms)", "mean length / Theta*", ser, logx=True, hline=1.0):
            md.insert(3, "")
            md.append("## Equal-time plot\n\n![equal time](equal_time_%s.svg)\n\nSuccess counts are in the equal-time table; "
                      "a planner with few solved worlds can look short here.\n" % g)

    md.append(bars(by, groups, anytime, mai, final, top_budget))
    with open(os.path.join(res, "report.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("wrote %s/report.md" % res)


def machine_block(res):
    path = os.path.join(res, "machine.txt")
    if os.path.exists(path):
        with open(path) as f:
            return "```\n" + f.read().strip() + "\n```\n"
    return ""


def bars(by, groups, anytime, mai, final, top_budget):
    out = ["## The issue's bars\n"]
    # 1. tuned success and length at 25 and 64
    ok1 = True
    lines = []
    for fam in ("urban", "walls"):
        for e in ("25", "64"):
            g = "%s-%s" % (fam, e)
            rows = by.get((g, "mpso-tuned"))
            if not rows:
                lines.append("  - %s: not run" % g)
                ok1 = False
                continue
            s = summarise(rows)
            met = s["success"] == s["n"] and s["mean"] is not None and s["mean"] <= 1.02 and s["worst"] <= 1.10
            ok1 = ok1 and met
            lines.append("  - %s: %d/%d solved, mean %s, worst %s: %s" % (g, s["success"], s["n"], fmt(s["mean"]), fmt(s["worst"]),
                                                                         "met" if met else "NOT met"))
    out.append("1. Tuned MPSO solves every urban and walls world at 25^3 and 64^3 with mean <= 1.02x and worst <= 1.10x "
               "Theta*: **%s**" % ("met" if ok1 else "not met"))
    out += lines
    # 2. equal time vs OMPL
    if anytime:
        rows = [r for r in anytime if r["planner"] == "mpso-tuned" and float(r["ompl_best"]) > 0]
        reached = [float(r["mpso_time_to_ompl_best_ms"]) for r in rows]
        fast = sum(1 for t in reached if 0 <= t <= top_budget / 10)
        out.append("2. At equal wall time shorter than every OMPL planner, and OMPL's best %g ms length reached >= 10x "
                   "sooner: MPSO tuned reached it within %g ms on **%d of %d** worlds with an OMPL path (see the "
                   "equal-time tables for the per-budget comparison)." % (top_budget, top_budget / 10, fast, len(rows)))
    # 3. Moving AI
    if mai:
        rows = [r for r in mai if r["planner"] == "mpso-tuned" and num(r, "optimum") <= 100]
        ok = [num(r, "length") / num(r, "optimum") for r in rows if r["valid"] == "1"]
        med = statistics.median(ok) if ok else None
        out.append("3. Moving AI A1, optimal length <= 100: tuned MPSO solved %d/%d, median length / optimum %s: **%s**" % (
            len(ok), len(rows), fmt(med), "met" if med is not None and med < 1.0 else "not met"))
    # 4. memory
    out.append("4. Memory fixed and small while grid searches grow: see the scaling table and plot (crossover stated there).")
    out.append("")
    return "\n".join(out)


if __name__ == "__main__":
    main()
