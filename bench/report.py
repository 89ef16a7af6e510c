#!/usr/bin/env python3
"""Turns mpso-bench's CSV files into bench/results/report.md and its plots.

The plots are drawn by matplotlib (Debian: python3-matplotlib), each written as
SVG and as PNG. Usage: report.py RESULTS_DIR
"""
import csv
import math
import os
import statistics
import sys
from collections import defaultdict

try:
    import matplotlib
    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt
    from matplotlib import ticker
except ImportError as e:
    sys.exit("report.py: %s cannot import matplotlib (%s): install Debian's python3-matplotlib "
             "(apt-get install python3-matplotlib)" % (sys.executable, e))

OMPL_RAW = ["ompl-rrtconnect", "ompl-rrtstar", "ompl-informedrrtstar", "ompl-bitstar"]
# OMPL's PathSimplifier run inside the same wall-time budget (mpso-bench: solve()
# for a share of the budget, simplification in the rest): the equal-time reference.
SIMPLIFY = "+simplify"
OMPL_SIMPLIFIED = [p + SIMPLIFY for p in OMPL_RAW]
PLANNER_ORDER = ["thetastar", "astar", "mpso-tuned", "mpso-paper", "pso-plain"] + OMPL_RAW + OMPL_SIMPLIFIED
OMPL = OMPL_RAW + OMPL_SIMPLIFIED


def table_head(md, columns):
    """A markdown table's header row and rule, for `columns` (a list of names)."""
    md.append("| " + " | ".join(columns) + " |")
    md.append("|" + "---|" * len(columns))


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
    if fam in ("urban", "walls", "sealed", "slabs", "scaling"):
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
    order = {"paper": 0, "urban": 1, "walls": 2, "sealed": 3, "slabs": 4, "movingai": 5, "scaling": 6}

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


# --- plots -----------------------------------------------------------------

COLOURS = {"mpso-tuned": "#d62728", "mpso-paper": "#ff7f0e", "pso-plain": "#bcbd22", "astar": "#1f77b4",
           "thetastar": "#17becf", "ompl-rrtconnect": "#2ca02c", "ompl-rrtstar": "#9467bd",
           "ompl-informedrrtstar": "#8c564b", "ompl-bitstar": "#e377c2"}
COLOURS.update({p + SIMPLIFY: COLOURS[p] for p in OMPL_RAW})  # same colour, dashed line

# Same output for the same CSV files: fixed ids in the SVG, no date in it; text kept as
# text (svg.fonttype none: half the size of glyph outlines, and searchable).
matplotlib.rcParams.update({"svg.hashsalt": "mpso-bench", "svg.fonttype": "none", "font.size": 10,
                            "axes.titlesize": 12, "legend.fontsize": 10})
PX_PER_INCH = 96  # what browsers and rsvg-convert take an SVG inch for


def line_chart(path, title, xlabel, ylabel, series, logx=False, logy=False, hline=None):
    """series: list of (name, [(x, y), ...]); points without a positive x and y are left out.
    Writes path (SVG) and the same picture as PNG next to it; False when there is nothing to draw."""
    series = [(name, [(x, y) for x, y in s if y is not None and y > 0 and x > 0]) for name, s in series]
    if not any(s for _, s in series):
        return False
    # 820 x 460 px in the PNG and in a browser (96 px per inch), the legend right of the axes
    fig = plt.figure(figsize=(820 / PX_PER_INCH, 460 / PX_PER_INCH), dpi=PX_PER_INCH)
    ax = fig.add_axes([0.09, 0.13, 0.555, 0.785])  # room for "ompl-informedrrtstar+simplify"
    for name, s in series:
        if s:
            dashed = "(" in name or SIMPLIFY in name
            ax.plot([x for x, _ in s], [y for _, y in s], color=COLOURS.get(name.split(" ")[0], "#444"),
                    linewidth=1.5, linestyle=(0, (4, 2)) if dashed else "-", marker="o", markersize=4.5, label=name,
                    clip_on=False)  # a point on a whole decade is drawn whole
    if hline is not None:
        ax.axhline(hline, color="black", linewidth=1, linestyle=(0, (5, 4)), zorder=1.5)  # under the series
    xs = sorted({x for _, s in series for x, _ in s})
    ys = [y for _, s in series for _, y in s] + ([hline] if hline is not None else [])
    if logx:  # a twentieth of a decade either side; a tick at every measured x
        ax.set_xscale("log")
        ax.set_xlim(xs[0] / 10 ** 0.05, xs[-1] * 10 ** 0.05)
    ax.xaxis.set_major_locator(ticker.FixedLocator(xs))
    ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: "%g" % v))
    ax.xaxis.set_minor_locator(ticker.NullLocator())
    if logy:  # whole decades, labelled 100k, 1M, ...
        ax.set_yscale("log")
        lo, hi = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
        ax.set_ylim(10 ** lo, 10 ** max(hi, lo + 1))
        ax.yaxis.set_major_locator(ticker.LogLocator(base=10, numticks=30))
        ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: tick_label(v)))
        ax.yaxis.set_minor_formatter(ticker.NullFormatter())
    else:
        pad = 0.05 * ((max(ys) - min(ys)) or 1.0)
        ax.set_ylim(min(ys) - pad, max(ys) + pad)
    ax.grid(True, which="major", color="#dddddd", linewidth=0.8)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    ax.set_title(title, loc="left", fontweight="bold")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, frameon=False, handlelength=2.5)
    fig.savefig(path, format="svg", metadata={"Date": None})
    fig.savefig(os.path.splitext(path)[0] + ".png", format="png", dpi=PX_PER_INCH)
    plt.close(fig)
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
              "raw paths after a %s ms budget, and (`+simplify`) the same planners with OMPL's PathSimplifier run "
              "inside the same wall-time budget (solve() for a share of it, simplification in the rest; every "
              "simplification step re-checked with the exact segment rule); the MPSO rows run to their own stop "
              "(convergence or iteration cap). Evaluations: fitness evaluations for MPSO/PSO, segment tests for "
              "A*/Theta*, state+motion validity calls for OMPL. Memory: *static* = `sizeof(Planner)` plus an exact-fit "
              "bit grid (the whole footprint of the core: no heap); *counted* = peak bytes of the search's own arrays plus "
              "its bit grid; OMPL memory is in the memory table (peak RSS growth of a child process). Times are medians of "
              "repeats (long runs timed once) on the 2-core machine of machine.txt; compare ratios, not absolute "
              "times.\n" % fmt(top_budget, 0))

    # headline table
    md.append("## Headline: every planner on every family\n")
    table_head(md, ["family", "planner", "success", "length / Theta* mean", "worst", "evaluations (median)",
                    "wall ms (median)", "CPU ms (median)", "memory"])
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
    table_head(md, ["family", "preset", "success", "length / Theta* mean", "worst", "evaluations median", "mean",
                    "iterations median"])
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
        table_head(md, ["family", "budget ms", "mpso-tuned", "mpso-paper"] + OMPL)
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
        md += simplification_table(runs, groups, budgets)
        vs_best, lines = equal_time_vs_best(runs, groups, budgets)
        md += lines
        if anytime:
            refs = anytime_refs(anytime)
            md.append("### Time for MPSO to reach the best OMPL length of the %g ms budget\n" % top_budget)
            md.append("Reference per world: the shortest path any OMPL planner of that kind returned at the %g ms budget. "
                      "Cells: worlds with such a path, MPSO reached it, within %g ms (10x sooner), median time ms.\n"
                      % (top_budget, top_budget / 10))
            table_head(md, ["family", "preset"] + [label for label, _, _ in refs])
            ag = defaultdict(list)
            for r in anytime:
                ag[(group_key(r), r["planner"])].append(r)
            for g in groups:
                for p in ("mpso-tuned", "mpso-paper"):
                    if not ag.get((g, p)):
                        continue
                    cells = []
                    for _, best_col, time_col in refs:
                        n, reached, fast = time_to_ompl(ag[(g, p)], best_col, time_col, top_budget)
                        cells.append("%d, %d, %d, %s" % (n, len(reached), fast,
                                                         fmt_ms(statistics.median(reached)) if reached else "–"))
                    md.append("| %s | %s | %s |" % (g, p, " | ".join(cells)))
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
        line_chart(os.path.join(res, "scaling_time.svg"), "Planning time vs grid edge (urban worlds)",
                   "grid edge (cells)", "CPU time per plan (ms, log)", [(p, s) for p, s in tser.items()], logx=True, logy=True)
        line_chart(os.path.join(res, "scaling_memory.svg"), "Memory vs grid edge (urban worlds)",
                   "grid edge (cells)", "bytes (log)", [(p, s) for p, s in mser.items()], logx=True, logy=True)
        # crossover: the smallest edge from which A* needs more than MPSO at every measured edge
        cross = None
        for e in reversed(edges):
            m = [num(r, "mem_bytes") for r in sc if int(r["edge"]) == e and r["planner"] == "mpso-tuned"]
            a = [num(r, "mem_bytes") for r in sc if int(r["edge"]) == e and r["planner"] == "astar"]
            if not (m and a and statistics.median(a) > statistics.median(m)):
                break
            cross = e
        # With the guide scratch lent, MPSO's static bytes are the grid's bit plane (rows of 32-bit words),
        # two more planes of labels, two mark bits per row word, and the planner (bench/src/main.cpp).
        def plane_words(edge):
            return edge * edge * math.ceil(edge / 32)
        planner = min(num(r, "mem_bytes") - 3 * 4 * plane_words(int(r["edge"])) - 8 * math.ceil(plane_words(int(r["edge"])) / 32)
                      for r in sc if r["planner"] == "mpso-tuned")
        md.append("Memory: MPSO's footprint is the bit grid (edge^2 rows of ceil(edge / 32) 32-bit words), the guide "
                  "scratch (two planes of the same size plus two bits per row word) and a constant planner (%s); the "
                  "grid searches hold per-cell search state for every cell "
                  "they touch. %s\n"
                  % (fmt_bytes(planner),
                     "A* needs more memory than MPSO at every measured edge from %s on." % cross if cross is not None
                     else "A* does not need more memory than MPSO at the largest measured edge."))

    if memory:
        md.append("## Memory: peak resident growth of one run in a child process\n")
        md.append("Measured as VmHWM after the run minus VmRSS before it (peak reset through /proc/self/clear_refs), "
                  "minus the growth of an empty child. The grid itself is loaded before the fork and not counted; "
                  "the core planner's static footprint is in the last column.\n")
        table_head(md, ["family", "edge", "planner", "peak RSS growth", "static footprint"])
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
        if line_chart(os.path.join(res, "equal_time_%s.svg" % g), "Length / Theta* at equal wall time (%s, solved worlds)" % g,
                      "budget (ms)", "mean length / Theta*", ser, logx=True, hline=1.0):
            md.insert(3, "")
            md.append("## Equal-time plot\n\n![equal time](equal_time_%s.svg)\n\nSuccess counts are in the equal-time table; "
                      "a planner with few solved worlds can look short here.\n" % g)

    md.append(bars(by, groups, anytime, mai, final, top_budget, vs_best if budgets else {}))
    with open(os.path.join(res, "report.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("wrote %s/report.md" % res)


def machine_block(res):
    path = os.path.join(res, "machine.txt")
    if os.path.exists(path):
        with open(path) as f:
            return "```\n" + f.read().strip() + "\n```\n"
    return ""


def anytime_refs(anytime):
    """(label, best column, time column) of the OMPL references in anytime.csv. Files written
    before the simplified variants existed have one reference, over the raw planners."""
    if anytime and "ompl_raw_best" in anytime[0]:
        return [("best simplified OMPL (reference)", "ompl_best", "mpso_time_to_ompl_best_ms"),
                ("best raw OMPL", "ompl_raw_best", "mpso_time_to_ompl_raw_best_ms")]
    return [("best raw OMPL", "ompl_best", "mpso_time_to_ompl_best_ms")]


def time_to_ompl(rows, best_col, time_col, top_budget):
    """Worlds with an OMPL path, MPSO's times to reach its length, how many within top_budget / 10."""
    rows = [r for r in rows if float(r[best_col]) > 0]
    reached = [float(r[time_col]) for r in rows if float(r[time_col]) >= 0]
    return len(rows), reached, sum(1 for t in reached if t <= top_budget / 10)


def simplification_table(runs, groups, budgets):
    """Raw against simplified OMPL, per planner and budget: lengths, what the simplifier did."""
    rb = defaultdict(list)
    for r in runs:
        if r["planner"].startswith("ompl-") and float(r["budget_ms"]) > 0:
            rb[(group_key(r), float(r["budget_ms"]), r["planner"])].append(r)
    if not any(p.endswith(SIMPLIFY) for _, _, p in rb):
        return []
    md = ["### OMPL raw against simplified (same wall-time budget)\n",
          "Simplified = solve() for a share of the budget (mpso-bench `--ompl-plan-share`, default 0.9), then "
          "OMPL's PathSimplifier steps (shortcutPath, smoothBSpline, reduceVertices, collapseCloseVertices, as "
          "in `PathSimplifier::simplify`) in what is left of the budget. Every step's result is snapped to the "
          "lattice and re-checked with the exact segment rule; a step that fails it (a shortcut that clips a "
          "corner once rounded) or ends after the deadline is undone. *Outcome*, over the solved worlds: the "
          "simplifier converged (OMPL's own stop) / was stopped by the deadline / had no time left after solve() "
          "(in brackets: runs whose path no step shortened, or whose every shortening step was undone). "
          "*Undone*: steps undone by the exact rule (runs with at least one).\n",
          "| family | budget ms | planner | raw: solved, mean (worst) | simplified: solved, mean (worst) | outcome | undone (runs) | wall ms median raw / simplified |",
          "|---|---|---|---|---|---|---|---|"]
    for g in groups:
        if g.startswith("sealed") or g.startswith("scaling"):
            continue
        for b in budgets:
            for p in OMPL_RAW:
                raw, simp = rb.get((g, b, p), []), rb.get((g, b, p + SIMPLIFY), [])
                if not raw and not simp:
                    continue
                cells = []
                for rows in (raw, simp):
                    s = summarise(rows) if rows else None
                    cells.append("%d/%d, %s (%s)" % (s["success"], s["n"], fmt(s["mean"]), fmt(s["worst"])) if s else "–")
                ok = [r for r in simp if r["valid"] == "1"]
                ends = [r["stop"].split("-unchanged")[0] for r in ok]
                outcome = "%d / %d / %d (%d)" % (tuple(sum(1 for e in ends if e == k) for k in ("converged", "deadline", "no-time"))
                                                 + (sum(1 for r in ok if r["stop"].endswith("-unchanged")),))
                undone = sum(int(float(r["iterations"])) for r in simp)
                undone_runs = sum(1 for r in simp if float(r["iterations"]) > 0)
                times = " / ".join(fmt_ms(statistics.median([num(r, "time_ms") for r in rows])) if rows else "–" for rows in (raw, simp))
                md.append("| %s | %g | %s | %s | %s | %s | %d (%d) | %s |" % (g, b, p, cells[0], cells[1], outcome if simp else "–",
                                                                            undone, undone_runs, times))
    md.append("")
    return md


def equal_time_vs_best(runs, groups, budgets):
    """Tuned MPSO against every simplified OMPL planner (the reference) and every raw one, per budget.
    Returns ({(group, budget, kind): met}, markdown lines); met = MPSO's mean length / Theta* is below the
    mean of every planner of that kind that solved a world within the budget."""
    eq = defaultdict(list)
    for r in runs:
        if float(r["budget_ms"]) > 0:
            eq[(group_key(r), float(r["budget_ms"]), r["planner"])].append(r)
    kinds = [("simplified", OMPL_SIMPLIFIED), ("raw", OMPL_RAW)]
    kinds = [(k, ps) for k, ps in kinds if any(eq.get((g, b, p)) for g in groups for b in budgets for p in ps)]
    met = {}
    if not kinds:
        return met, []
    md = ["### Equal wall time: tuned MPSO against the best OMPL planner\n",
          "Per family and budget: tuned MPSO's mean length / Theta*, the OMPL planner of each kind with the lowest "
          "mean, whether MPSO's mean is below every such planner's mean (planners that solved nothing within the "
          "budget do not count) and on how many worlds MPSO's path is shorter than every path of that kind "
          "(a planner without a path counts as beaten; MPSO without a path loses). The simplified planners, "
          "when they were run, are the reference for the bars below.\n",
          "| family | budget ms | mpso-tuned | " + " | ".join(
              "best %s OMPL | MPSO below all | MPSO shortest on" % k for k, _ in kinds) + " |",
          "|---|---|---|" + "---|---|---|" * len(kinds)]
    for g in groups:
        if g.startswith("sealed") or g.startswith("scaling"):
            continue
        for b in budgets:
            mrows = eq.get((g, b, "mpso-tuned"))
            if not mrows:
                continue
            ms = summarise(mrows)
            cells = ["%d/%d, %s" % (ms["success"], ms["n"], fmt(ms["mean"]))]
            for kind, ps in kinds:
                stats = [(p, summarise(eq[(g, b, p)])) for p in ps if eq.get((g, b, p))]
                solved = [(p, st) for p, st in stats if st["mean"] is not None]
                if not stats:
                    cells += ["–", "–", "–"]
                    continue
                ok = ms["mean"] is not None and all(ms["mean"] < st["mean"] for _, st in solved)
                met[(g, b, kind)] = ok
                best = min(solved, key=lambda x: x[1]["mean"]) if solved else None
                length = defaultdict(dict)
                for p, _ in stats:
                    for r in eq[(g, b, p)]:
                        length[r["world"]][p] = num(r, "length") if r["valid"] == "1" else None
                wins = 0
                for r in mrows:
                    if r["valid"] != "1":
                        continue
                    m = num(r, "length")
                    if all(v is None or m < v for v in length.get(r["world"], {}).values()):
                        wins += 1
                cells.append("%s %d/%d, %s" % (best[0], best[1]["success"], best[1]["n"], fmt(best[1]["mean"])) if best else "none solved")
                cells.append("yes" if ok else "**no**")
                cells.append("%d/%d" % (wins, len(mrows)))
            md.append("| %s | %g | %s |" % (g, b, " | ".join(cells)))
    md.append("")
    return met, md


def bars(by, groups, anytime, mai, final, top_budget, vs_best):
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
    # 2. equal time vs OMPL: the simplified planners are the reference when they were run
    if anytime or vs_best:
        kind = "simplified" if any(k == "simplified" for _, _, k in vs_best) else "raw"
        out.append("2. At equal wall time shorter than every OMPL planner, and OMPL's best %g ms length reached >= 10x "
                   "sooner (reference: the %s OMPL planners%s):" % (
                       top_budget, kind, ", PathSimplifier inside the same budget" if kind == "simplified" else ""))
        for b in sorted({b for _, b, k in vs_best if k == kind}):
            cells = [(g, vs_best[(g, b, kind)]) for g in groups if (g, b, kind) in vs_best]
            out.append("  - %g ms, MPSO's mean below every %s planner's: met in %s; not met in %s" % (
                b, kind, ", ".join(g for g, ok in cells if ok) or "none",
                ", ".join(g for g, ok in cells if not ok) or "none"))
        for label, best_col, time_col in (anytime_refs(anytime) if anytime else []):
            n, _, fast = time_to_ompl([r for r in anytime if r["planner"] == "mpso-tuned"], best_col, time_col, top_budget)
            out.append("  - %s length of the %g ms budget reached by tuned MPSO within %g ms: **%d of %d** worlds" % (
                label, top_budget, top_budget / 10, fast, n))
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
