#!/usr/bin/env python3
"""Large valid scenario JSON files for the hostile-input tests (issue 12).

    big_scenario.py cells COUNT OUT
        A 256^3 grid whose obstacle is COUNT single "cells" entries, written
        compactly: a solid block at x, y < 100, z < 200 (2,000,000 distinct
        cells), repeated from its first cell when COUNT is larger (duplicates
        are valid). Start and goal lie outside the block: it is plannable.
        2,000,000 cells are 22.5 MB, 9,000,000 are 100.7 MB.

    big_scenario.py boxes EDGE COPIES OUT
        An EDGE^3 grid with COPIES copies of the box that fills all of it but
        its top layer, where start and goal are: a small file whose boxes
        claim COPIES times the grid's volume.
"""
import json
import sys


def cells(count, out):
    with open(out, "w") as f:
        f.write('{"name":"big-cells","grid":[256,256,256],"start":[200,200,0],"goal":[250,250,250],'
                '"obstacles":[],"cells":[')
        block = 100 * 100 * 200
        parts = []
        written = 0
        for i in range(count):
            j = i % block
            parts.append("[%d,%d,%d]" % (j % 100, (j // 100) % 100, j // 10000))
            if len(parts) == 100000 or i == count - 1:
                f.write(("," if written else "") + ",".join(parts))
                written += len(parts)
                parts = []
        f.write("]}\n")


def boxes(edge, copies, out):
    n = edge
    box = {"min": [0, 0, 0], "max": [n - 1, n - 1, n - 2]}
    world = {"name": "boxes", "grid": [n, n, n], "start": [0, 0, n - 1], "goal": [n - 1, n - 1, n - 1],
             "obstacles": [box] * copies}
    with open(out, "w") as f:
        json.dump(world, f)


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "cells":
        cells(int(sys.argv[2]), sys.argv[3])
    elif len(sys.argv) == 5 and sys.argv[1] == "boxes":
        boxes(int(sys.argv[2]), int(sys.argv[3]), sys.argv[4])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
