#!/usr/bin/env python3
"""Writes the hand-made seeds of corpus/c_api (the byte layout of fuzz_c_api.cpp).

Run from anywhere: python3 host_tests/fuzz/make_c_api_seeds.py. The corpus is
committed; rerun only when the input layout of fuzz_c_api.cpp changes.
"""
import os
import struct

import seed_writer

HERE = os.path.dirname(os.path.abspath(__file__))
CAP = 25  # MPSO_C_GRID_X/Y/Z of the default build


class W(seed_writer.W):
    def coord(self, v):  # coord(): a tag byte, then range(-2, CAP + 2)
        return self.u8(0).rng(-2, CAP + 2, v)

    def cell(self, c):
        for v in c:
            self.coord(v)
        return self

    # The operations (op byte % 16 in fuzz_c_api.cpp).
    def pick(self, index):
        return self.u8(0).u8(index)

    def reset(self, e):
        return self.u8(1).cell(e)

    def set(self, c, occupied):
        self.u8(2).cell(c)
        return self.u8(1) if occupied else self.u8(0).u8(1)

    def box(self, lo, hi, occupied=True):
        return self.u8(3).cell(lo).cell(hi).u8(1).u8(1 if occupied else 0)

    def paper(self, which):
        return self.u8(5).rng(-1, 3, which).u8(0)

    def params(self, paper, iters, particles, waypoints, mask=0):
        return self.u8(1 if paper else 0).rng(0, 30, iters).rng(0, 11, particles).rng(0, 9, waypoints).u16(mask)

    def start(self, s, g, paper=True, iters=20, particles=10, waypoints=8, seed=1):
        self.u8(8).params(paper, iters, particles, waypoints).u8(0).cell(s).cell(g).u8(1)
        return self.u32(seed)

    def step(self, budget):
        return self.u8(10).u8(1).rng(0, 50, budget).u8(0)

    def plan(self, s, g, paper=True, iters=20, particles=10, waypoints=8, seed=1):
        return self.u8(13).params(paper, iters, particles, waypoints).cell(s).cell(g).u8(0).u32(seed)

    def read(self, index):
        return self.u8(14).u8(0).rng(-1, 11, index).u8(0)

    def text(self, v):
        return self.u8(15).u8(1).u32(v)


seeds = {}
seeds["plan-paper-env2"] = W().paper(2).plan((2, 2, 2), (23, 23, 23)).read(0).read(9).read(10).b
seeds["plan-paper-env1-tuned"] = W().paper(1).plan((2, 2, 2), (23, 23, 23), paper=False).read(5).b
w = W().paper(2).start((2, 2, 2), (23, 23, 23))
for _ in range(6):
    w.step(7)
w.set((3, 3, 3), True).step(7).read(0)  # a grid edit mid-search ends it
w.start((2, 2, 2), (23, 23, 23), seed=9)
for _ in range(40):
    w.step(50)
seeds["edit-mid-search"] = w.b
w = W().reset((7, 5, 3)).box((3, 0, 0), (3, 3, 2)).plan((0, 0, 0), (6, 4, 2), waypoints=3).read(4)
w.set((3, 4, 1), True).plan((0, 0, 0), (6, 4, 2)).read(0)  # sealed: proven unreachable
seeds["odd-extent-wall"] = w.b
w = W().pick(2)  # NULL instance: every call refused
for op in range(16):
    w.u8(op).u32(0).u32(0)
seeds["null-instance"] = w.b
w = W()
for v in (0, 1, 13, 14, 15, 16, 0xFFFFFFFF, 0x80000000, 0x7FFFFFFF, 1000):
    w.text(v)
seeds["status-texts"] = w.b
w = W().paper(2).start((2, 2, 2), (23, 23, 23), particles=0).step(1).start((2, 2, 2), (2, 2, 2)).step(1)
w.start((0, 0, -1), (23, 23, 23)).u8(10).u8(1).rng(0, 50, 0).u8(0)  # refused starts, budget 0
seeds["refusals"] = w.b
w = W().pick(1).paper(1).start((2, 2, 2), (23, 23, 23)).pick(0).paper(2).start((2, 2, 2), (23, 23, 23))
for k in range(20):
    w.pick(k % 2).step(25)
seeds["two-instances"] = w.b

seed_writer.write_inputs(os.path.join(HERE, "corpus", "c_api"), seeds, "seeds")
