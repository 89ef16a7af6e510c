#!/usr/bin/env python3
"""Writes the hand-made seeds of corpus/core (the byte layout of fuzz_core.cpp).

Run from anywhere: python3 host_tests/fuzz/make_seeds.py. The corpus is
committed; rerun only when the input layout of fuzz_core.cpp changes.
"""
import os
import struct

import seed_writer

HERE = os.path.dirname(os.path.abspath(__file__))


class W(seed_writer.W):
    def coord(self, cap, v):  # read_coord: tag byte, then range(-3, cap + 3)
        return self.u8(0).rng(-3, cap + 3, v)

    def cell(self, caps, c):
        for cap, v in zip(caps, c):
            self.coord(cap, v)
        return self

    def f32(self, v):  # raw float (tag byte past the table)
        return self.u8(0xFF).u32(struct.unpack("<I", struct.pack("<f", v))[0])


BIG = (25, 25, 25)
ODD = (7, 5, 3)


def planner(w, caps, s, d, preset, iters, particles, waypoints, maxp, maxw, mask=0, fields=b"", seed=1):
    w.cell(caps, s).cell(caps, d)
    w.u8(preset).rng(0, 24, iters).rng(1, maxp, particles).rng(1, maxw, waypoints).u16(mask)
    w.b += fields
    w.u32(seed)
    return w


# The "what" byte after the grid: bit 0 set skips the segments, bit 1 set
# skips the planner, bit 2 set plans twice (a re-plan on the same planner).
def seed_paper_env(boxes, preset, what=1):
    w = W().u8(1)  # big grid
    w.cell(BIG, (25, 25, 25)).u8(2).u8(len(boxes))
    for lo, hi in boxes:
        w.cell(BIG, lo).cell(BIG, hi).u8(0)  # occupied
    w.u8(what)
    if what & 1 == 0:  # segments between random lattice points and cell centres
        w.u8(20)
        for k in range(20):
            for _ in range(6):
                if k % 2:
                    w.u8(0xE0).rng(0, 24, (k * 7) % 25)
                else:
                    w.u8(0).rng(-256, 25 * 256, (k * 1237) % (26 * 256) - 256)
        w.u8(2)
        for v in (1.5, float("nan"), 3.0, 20.0, float("inf"), 0.25):
            w.f32(v)
        for v in (2.0, 2.0, 2.0, 23.0, 23.0, 23.0):
            w.f32(v)
    if what & 2 == 0:
        planner(w, BIG, (2, 2, 2), (23, 23, 23), preset, 20, 10, 8, 12, 10)
    return bytes(w.b)


ENV1 = [((10, 10, 0), (14, 14, 24))]
ENV2 = [((10, 10, 0), (14, 14, 20)), ((4, 12, 0), (8, 16, 14)), ((12, 4, 0), (16, 8, 16)),
        ((18, 10, 0), (21, 14, 18)), ((10, 18, 0), (14, 21, 22)), ((6, 6, 8), (9, 9, 12)),
        ((15, 15, 10), (18, 18, 15)), ((17, 17, 18), (21, 21, 21))]

seeds = {
    "paper-env1-tuned": seed_paper_env(ENV1, 1),
    "paper-env1-paper": seed_paper_env(ENV1, 0),
    "paper-env2-tuned": seed_paper_env(ENV2, 1),
    "paper-env2-plain": seed_paper_env(ENV2, 2),
    "paper-env2-segments": seed_paper_env(ENV2, 1, what=2),
}

# Odd 7x5x3 grid, a wall with a hole, clearance 1, segments and a plan.
w = W().u8(0).cell(ODD, (7, 5, 3)).u8(2 | 8).u8(2)
w.cell(ODD, (3, 0, 0)).cell(ODD, (3, 4, 2)).u8(0)
w.cell(ODD, (3, 2, 1)).cell(ODD, (3, 2, 1)).u8(1)  # clear the hole
w.u8(0).rng(-2, 9, 0)  # clearance tag, clearance 0
w.u8(0)  # segments and planner
w.u8(12)
for _ in range(12):
    for _ in range(6):
        w.u8(0).rng(-256, 7 * 256, 300)
w.u8(0)
planner(w, ODD, (0, 0, 0), (6, 4, 2), 1, 10, 4, 3, 4, 3)
seeds["odd-wall"] = bytes(w.b)

# Unreachable goal: a full wall, the planner must never claim a path.
w = W().u8(0).cell(ODD, (7, 5, 3)).u8(2).u8(1)
w.cell(ODD, (3, 0, 0)).cell(ODD, (3, 4, 2)).u8(0).u8(1)
planner(w, ODD, (0, 0, 0), (6, 4, 2), 0, 24, 4, 3, 4, 3)
seeds["odd-unreachable"] = bytes(w.b)

# Bad floats in every coefficient (NaN, inf, denormal, negative, huge).
fields = bytearray()
for v in (float("nan"), float("inf"), 1e-45, -1.0, 3e38, 0.0):
    fields += b"\xff" + struct.pack("<f", v)
w = W().u8(1).cell(BIG, (25, 25, 25)).u8(0).u8(1)
planner(w, BIG, (2, 2, 2), (23, 23, 23), 1, 5, 10, 8, 12, 10, mask=0x4 | 0x8 | 0x10 | 0x20 | 0x40 | 0x200,
        fields=bytes(fields))
seeds["bad-floats"] = bytes(w.b)

# Start outside, goal outside, equal, blocked: the refusals.
w = W().u8(0).cell(ODD, (0, 5, 3)).u8(0).u8(1 | 4)
planner(w, ODD, (0, 0, 0), (6, 4, 2), 1, 5, 4, 3, 4, 3)
planner(w, ODD, (-1, 0, 0), (6, 4, 2), 1, 5, 4, 3, 4, 3)
seeds["refusals"] = bytes(w.b)

# Inflate the odd grid by more than its size, then plan on what is left.
w = W().u8(0).cell(ODD, (7, 5, 3)).u8(4 | 8).u8(1).cell(ODD, (3, 2, 1)).u8(0)
w.u8(0).rng(-2, 9, 9).u8(1)
planner(w, ODD, (0, 0, 0), (6, 4, 2), 1, 5, 4, 3, 4, 3)
seeds["inflate-over"] = bytes(w.b)


# --- inputs of core bugs found and fixed, replayed forever (regressions/core, README.md) ---
fixed = {}

# step(1) all the way with refinement on: every unit must be one evaluation
# (found double-counted during development of this fuzzer; fixed in 700cdde).
w = W().u8(0).cell(ODD, (7, 5, 3)).u8(0).u8(1)
planner(w, ODD, (0, 0, 0), (6, 4, 2), 1, 10, 4, 3, 4, 3)
for _ in range(120):
    w.u8(0).rng(0, 40, 1)
seeds["step-budget-one"] = bytes(w.b)

# F3: a lattice point near INT32_MAX overflows p0 = a.x + 128 in count_blocked_cells.
w = W().u8(0).cell(ODD, (7, 5, 3)).u8(0).u8(2).u8(1)
w.u8(0xF0).u32(0x7FFFFFFF)
for _ in range(5):
    w.u8(0).rng(-256, 7 * 256, 300)
w.u8(0)
fixed["f3-lattice-overflow"] = bytes(w.b)

seed_writer.write_inputs(os.path.join(HERE, "corpus", "core"), seeds, "seeds")
seed_writer.write_inputs(os.path.join(HERE, "regressions", "core"), fixed, "regressions")
