#!/usr/bin/env python3
"""Plan time against route length on Moving AI A1 (issue 19): reads the runs.csv of a bench run
with the movingai family (e.g. `bench/run.sh --families movingai --movingai-first 50
--movingai-stride 200 --no-ompl`), draws one point per row and planner (listed optimum against
CPU time per plan, both axes log) and prints a Markdown table per length bucket with the bars.

    movingai_time.py DIR            # writes DIR/movingai_time.svg and .png, the table to stdout
"""
import csv
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report  # noqa: E402  (its colours, fonts and number formats)

PLANNERS = ["astar", "thetastar", "mpso-tuned"]
BUCKETS = [(0, 50), (50, 100), (100, 200), (200, 400), (400, 10000)]
BAR_RATIO = 0.5   # median tuned CPU / A* CPU
BAR_MS = 2000.0   # no row over this much CPU


def rows_by_world(path):
    by = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if r["family"] == "movingai" and float(r["budget_ms"]) == 0 and r["planner"] in PLANNERS:
                by.setdefault(r["world"], {})[r["planner"]] = r
    return {w: d for w, d in by.items() if all(p in d for p in PLANNERS)}


def scatter(path, worlds):
    plt = report.plt
    fig = plt.figure(figsize=(820 / report.PX_PER_INCH, 460 / report.PX_PER_INCH), dpi=report.PX_PER_INCH)
    ax = fig.add_axes([0.09, 0.13, 0.62, 0.785])
    for p in PLANNERS:
        pts = sorted((float(d[p]["optimum"]), float(d[p]["cpu_ms"])) for d in worlds.values())
        ax.plot([x for x, _ in pts], [y for _, y in pts], color=report.COLOURS[p], linestyle="none", marker="o",
                markersize=4.5, label=p)
    ax.axhline(BAR_MS, color="black", linewidth=1, linestyle=(0, (5, 4)), zorder=1.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_major_locator(report.ticker.FixedLocator([10, 20, 50, 100, 200, 500, 1000]))
    ax.xaxis.set_major_formatter(report.ticker.FuncFormatter(lambda v, _: "%g" % v))
    ax.xaxis.set_minor_formatter(report.ticker.NullFormatter())
    ax.yaxis.set_major_formatter(report.ticker.FuncFormatter(lambda v, _: report.tick_label(v)))
    ax.grid(True, which="major", color="#dddddd", linewidth=0.8)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    ax.set_title("Moving AI A1: CPU time per plan against route length", loc="left", fontweight="bold")
    ax.set_xlabel("listed optimal length (cells, log)")
    ax.set_ylabel("CPU ms per plan (log); dashed: 2 s")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, frameon=False)
    fig.savefig(path, format="svg", metadata={"Date": None})
    fig.savefig(os.path.splitext(path)[0] + ".png", format="png", dpi=report.PX_PER_INCH)
    plt.close(fig)


def table(worlds):
    cpu = {p: {w: float(d[p]["cpu_ms"]) for w, d in worlds.items()} for p in PLANNERS}
    opt = {w: float(d["astar"]["optimum"]) for w, d in worlds.items()}
    out = ["| optimal length | rows | A* CPU ms (median) | Theta* | tuned MPSO | tuned / A* (median) | tuned length / optimum (median) |",
           "|---|---|---|---|---|---|---|"]
    for lo, hi in BUCKETS + [(0, 10000)]:
        ws = [w for w in worlds if lo < opt[w] <= hi]
        if not ws:
            continue
        ratio = statistics.median(cpu["mpso-tuned"][w] / cpu["astar"][w] for w in ws)
        length = statistics.median(float(worlds[w]["mpso-tuned"]["length"]) / opt[w] for w in ws)
        label = "all" if (lo, hi) == (0, 10000) else "(%d, %d]" % (lo, hi)
        out.append("| %s | %d | %s | %s | %s | %.3f | %.3f |" % (
            label, len(ws), *(report.fmt_ms(statistics.median(cpu[p][w] for w in ws)) for p in PLANNERS), ratio, length))
    ws = list(worlds)
    ratio = statistics.median(cpu["mpso-tuned"][w] / cpu["astar"][w] for w in ws)
    worst = max(cpu["mpso-tuned"].values())
    valid = sum(1 for d in worlds.values() if d["mpso-tuned"]["valid"] == "1")
    over = sum(1 for v in cpu["mpso-tuned"].values() if v > BAR_MS)
    out.append("")
    out.append("Tuned MPSO: %d of %d rows solved and valid; median CPU %.3fx A*'s (bar <= %.1fx: %s); slowest row "
               "%s ms, %d rows over %.0f ms (bar: none: %s)." % (
                   valid, len(ws), ratio, BAR_RATIO, "met" if ratio <= BAR_RATIO else "not met",
                   report.fmt_ms(worst), over, BAR_MS, "met" if over == 0 else "not met"))
    return "\n".join(out)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    worlds = rows_by_world(os.path.join(folder, "runs.csv"))
    if not worlds:
        sys.exit("movingai_time.py: no A1 rows with A*, Theta* and the tuned MPSO in %s/runs.csv" % folder)
    scatter(os.path.join(folder, "movingai_time.svg"), worlds)
    print(table(worlds))


if __name__ == "__main__":
    main()
