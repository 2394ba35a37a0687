#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_state_validation (corpus/state_validation/):
valid CDR samples of each wire type behind the target's 4-byte header."""
import math
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "state_validation")


class Cdr:
    """Little-endian CDR with the encapsulation header; alignment counts from after it."""

    def __init__(self):
        self.b = bytearray()

    def align(self, n):
        while len(self.b) % n:
            self.b.append(0)

    def put(self, fmt, v, n):
        self.align(n)
        self.b += struct.pack("<" + fmt, v)

    def u8(self, v): self.put("B", v, 1)
    def u32(self, v): self.put("I", v, 4)
    def i32(self, v): self.put("i", v, 4)
    def u64(self, v): self.put("Q", v, 8)
    def f64(self, v): self.put("d", v, 8)

    def string(self, s):
        data = s.encode() + b"\0"
        self.u32(len(data))
        self.b += data

    def vec3(self, x, y, z):
        for v in (x, y, z):
            self.f64(v)

    def payload(self):
        return bytes([0x00, 0x01, 0x00, 0x00]) + bytes(self.b)


RUN = 0x1234ABCD


def state(agent=0, step=3, pos=(0.0, -250.0, 0.0), status=0):
    c = Cdr()
    c.u32(agent); c.u64(RUN); c.u64(step)
    c.vec3(*pos); c.vec3(0.0, 18.0, 0.0); c.vec3(0.0, 0.0, math.pi / 2); c.vec3(0.0, 0.0, 0.0)
    c.u8(status); c.u32(0); c.f64(1.5e-5)
    return c.payload()


def tick(active=(0, 1), command=0):
    c = Cdr()
    c.u64(RUN); c.u64(3); c.f64(0.75); c.u64(140)
    c.u32(len(active))
    for a in active:
        c.u32(a)
    c.u32(command)
    return c.payload()


def event(type_=0):
    c = Cdr()
    c.u64(RUN); c.u8(type_); c.u64(7); c.f64(1.8); c.u32(0); c.u32(1); c.u32(0); c.f64(4.2)
    return c.payload()


def outcome():
    c = Cdr()
    c.u64(RUN); c.string("s2_head_on"); c.u64(1); c.u64(140); c.f64(35.0)
    c.u32(0); c.u32(2); c.u32(2); c.u8(0)
    c.u32(1)  # pairs
    c.u32(0); c.u32(1); c.f64(31.7); c.f64(26.7); c.f64(13.9); c.u32(0)
    c.u32(2)  # agents
    for i, name in enumerate(("A1", "A2")):
        c.u32(i); c.string(name); c.u32(1); c.u32(1); c.u32(1); c.f64(34.75); c.u32(0); c.u8(1)
    c.u64(0xC1DD80D1589BFAE7); c.f64(0.156); c.u32(0)
    return c.payload()


def assign(yaml):
    c = Cdr()
    c.string("host/1234/abcd"); c.u64(RUN); c.u32(0); c.u64(1); c.u8(0)
    c.string(yaml); c.u32(2); c.u32(3)
    return c.payload()


def header(kind, own_run=True, agents=2, first=0, width=8):
    return bytes([kind | (0x80 if own_run else 0), agents, first, width])


def main():
    os.makedirs(OUT, exist_ok=True)
    scenario = open(os.path.join(os.path.dirname(OUT), "scenario_loader", "s2_head_on.yaml")).read()
    seeds = {
        "state_ok": header(0) + state(),
        "state_nan": header(0) + state(pos=(float("nan"), 0.0, 0.0)),
        "state_unknown_agent": header(0) + state(agent=7),
        "state_future_step": header(0) + state(step=200),
        "state_wrong_run": header(0, own_run=False) + state(),
        "tick_ok": header(1) + tick(),
        "tick_unordered": header(1) + tick(active=(1, 0)),
        "tick_shutdown": header(1) + tick(active=(), command=2),
        "event_collision": header(2) + event(0),
        "event_waypoint": header(2) + event(1),
        "outcome_ok": header(3) + outcome(),
        "assign_s2": header(4) + assign(scenario),
    }
    for name, data in seeds.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
