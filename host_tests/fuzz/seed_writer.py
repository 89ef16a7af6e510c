"""The byte writer of the hand-made fuzz seeds: the inverse of fuzz_input.hpp's
Input (little-endian u8/u16/u32; range(lo, hi) reads a u16 offset from lo),
and the writing of a set of inputs into their folder."""
import os
import struct


def write_inputs(folder, inputs, what):
    """Writes each input of the dict name -> bytes as folder/name (the folder made if missing)."""
    os.makedirs(folder, exist_ok=True)
    for name, data in inputs.items():
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data)
    print(f"wrote {len(inputs)} {what} to {folder}")


class W:
    def __init__(self):
        self.b = bytearray()

    def u8(self, v):
        self.b.append(v & 0xFF)
        return self

    def u16(self, v):
        self.b += struct.pack("<H", v & 0xFFFF)
        return self

    def u32(self, v):
        self.b += struct.pack("<I", v & 0xFFFFFFFF)
        return self

    def rng(self, lo, hi, v):  # Input::range(lo, hi) yields v
        assert lo <= v <= hi
        return self.u16(v - lo)
