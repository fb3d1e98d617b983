"""Hostile and malformed evaluation requests from a seeded generator, for the worker fuzz.

:func:`fuzz_requests` yields request payloads of every kind a worker may receive from a
broken or malicious master: random bytes, msgpack of the wrong shape, wrong types, every
settings key of both problems at extreme and absurd values, huge payloads, hostile XML, and
now and then a short valid request. The same seed gives the same cases.

``tests/worker/test_fuzz.py`` sends a few thousand to a real worker process in CI;
``make fuzz`` sends 100,000 (``python -m tests.fuzz --cases 100000``) and reports.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import time
from collections import Counter
from collections.abc import Iterator
from pathlib import Path

import msgpack
import numpy as np

from snakebot.common.hexapod_config import HexapodConfig
from snakebot.common.sim_config import SimConfig

ROOT = Path(__file__).resolve().parent.parent
SIDEWINDER = (ROOT / "examples" / "sidewinder.xml").read_text(encoding="utf-8")
TRIPOD = (ROOT / "examples" / "hexapod" / "tripod.xml").read_text(encoding="utf-8")
SIM_KEYS = [f.name for f in dataclasses.fields(SimConfig)]
HEXAPOD_KEYS = [f.name for f in dataclasses.fields(HexapodConfig)]
EXTREMES = [0, -1, 1, 2, 7, 10**6, 2**31 - 1, 2**63 - 1, -(2**63), 2**64 - 1, 0.0, -0.0, 1e-300,
            1e-10, 1e-5, 1e308, -1e308, math.inf, -math.inf, math.nan, 0.5, 3.0, 100.0,
            True, False, None, "", "x" * 40, "flat", "terrain", "pen", "spread:4",
            "dead:1+99", "Euler", "RK4", "yaw", "pitch", [], [1, 2], {}, {"a": 1}, b"\x00"]
HOSTILE_XML = [
    '<?xml version="1.0"?><!DOCTYPE g [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;&a;">]>'
    '<genotype version="1"><horizontal><const value="&b;"/></horizontal>'
    '<vertical><adf/></vertical></genotype>',
    '<!DOCTYPE g [<!ENTITY x SYSTEM "file:///etc/passwd">]><genotype version="1">'
    '<horizontal><const value="&x;"/></horizontal><vertical><adf/></vertical></genotype>',
    '<genotype version="1"><horizontal>' + "<sin>" * 5000 + "<time/>" + "</sin>" * 5000
    + '</horizontal><vertical><adf/></vertical></genotype>',
    '<genotype version="1"><horizontal><div><time/><const value="0"/></div></horizontal>'
    '<vertical><mul><const value="1e308"/><const value="1e308"/></mul></vertical></genotype>',
    '<genotype version="1"><horizontal><const value="nan"/></horizontal>'
    '<vertical><const value="inf"/></vertical></genotype>',
    "<cpg version='1' bits='" + "1" * 64 + "'/>",
    "<cpg version='1' bits='" + "0" * 65 + "' extra='1'/>",
    "\x00" * 100, "<" * 10000, "",
]


def _value(rng: np.random.Generator, default: object) -> object:
    """A value for one settings key: an extreme, a perturbed default, or random junk."""
    pick = rng.random()
    if pick < 0.5:
        return EXTREMES[int(rng.integers(len(EXTREMES)))]
    if pick < 0.85 and isinstance(default, (int, float)) and not isinstance(default, bool):
        scale = float(10 ** rng.uniform(-6, 6)) * (1 if rng.random() < 0.8 else -1)
        value = default * scale if default else scale
        return int(value) if isinstance(default, int) and abs(value) < 2**62 else value
    return bytes(rng.integers(0, 256, int(rng.integers(0, 20))).astype(np.uint8)).decode(
        "latin-1")


def _settings(rng: np.random.Generator, keys: list[str], defaults: object) -> dict:
    chosen = rng.choice(keys, size=int(rng.integers(1, 5)), replace=False)
    return {str(k): _value(rng, getattr(defaults, str(k))) for k in chosen}


def _short(problem: str) -> dict:
    del problem  # both problems: a 0.4 s trial
    return {"duration": 0.4}


def fuzz_requests(seed: int, count: int) -> Iterator[tuple[str, bytes]]:
    """``count`` (kind, payload) pairs from ``seed``."""
    rng = np.random.default_rng(seed)
    sim_defaults, hexapod_defaults = SimConfig(), HexapodConfig()
    for index in range(count):
        kind = rng.choice(["bytes", "shape", "types", "sim", "hexapod", "huge", "xml",
                           "valid"], p=[0.1, 0.1, 0.1, 0.3, 0.15, 0.02, 0.1, 0.13])
        request_id = f"f{index}"
        if kind == "bytes":
            payload = bytes(rng.integers(0, 256, int(rng.integers(0, 600))).astype(np.uint8))
        elif kind == "shape":
            shapes = [[], 1, "x", None, {"v": 1}, {"v": 1, "id": request_id},
                      [1, request_id, SIDEWINDER, {}], {"v": "1", "id": 3, "genotype": 4},
                      {1: 2}, {"v": 1, "id": request_id, "genotype": SIDEWINDER, "sim": []}]
            payload = msgpack.packb(shapes[int(rng.integers(len(shapes)))])
        elif kind == "types":
            request = {"v": 1, "id": request_id, "genotype": SIDEWINDER, "sim": _short(
                "snakebot"), "problem": "snakebot"}
            key = str(rng.choice(list(request)))
            request[key] = EXTREMES[int(rng.integers(len(EXTREMES)))]
            payload = msgpack.packb(request)
        elif kind in ("sim", "hexapod"):
            problem = "snakebot" if kind == "sim" else "hexapod"
            keys, defaults = ((SIM_KEYS, sim_defaults) if kind == "sim"
                              else (HEXAPOD_KEYS, hexapod_defaults))
            settings = {**_short(problem), **_settings(rng, keys, defaults)}
            payload = msgpack.packb({"v": 1, "id": request_id, "genotype": SIDEWINDER
                                     if kind == "sim" else TRIPOD, "sim": settings,
                                     "problem": problem})
        elif kind == "huge":
            size = int(rng.integers(1, 8)) * 1_000_000
            payload = msgpack.packb({"v": 1, "id": request_id, "genotype": "<" * size,
                                     "sim": {}})
        elif kind == "xml":
            text = HOSTILE_XML[int(rng.integers(len(HOSTILE_XML)))]
            problem = "hexapod" if rng.random() < 0.3 else "snakebot"
            payload = msgpack.packb({"v": 1, "id": request_id, "genotype": text,
                                     "sim": _short(problem), "problem": problem})
        else:
            problem = "hexapod" if rng.random() < 0.3 else "snakebot"
            payload = msgpack.packb({"v": 1, "id": request_id, "genotype": TRIPOD
                                     if problem == "hexapod" else SIDEWINDER,
                                     "sim": _short(problem), "problem": problem})
        yield str(kind), payload


def main(argv: list[str] | None = None) -> int:
    """``make fuzz``: send the cases to a real worker process and report."""
    from tests.worker.test_fuzz import (
        OVERSIZE_MB,
        OVERSIZE_RSS_RATIO,
        FuzzReport,
        fuzz_worker,
    )

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=100_000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    started = time.monotonic()
    report: FuzzReport = fuzz_worker(args.seed, args.cases, progress=True)
    print(f"{args.cases} cases in {time.monotonic() - started:.0f} s: "
          f"{dict(Counter(report.statuses).most_common())}")
    print(f"worker RSS {report.rss_start_mb:.0f} MB after warm-up, "
          f"{report.rss_end_mb:.0f} MB at the end of the cases; alive: {report.alive}; "
          f"fitness before {report.fitness_before:.4f}, after {report.fitness_after:.4f}")
    print(f"worker RSS {report.rss_before_oversize_mb:.0f} MB before the oversize payloads "
          f"({', '.join(f'{mb} MB' for mb in OVERSIZE_MB)}), "
          f"{report.rss_after_oversize_mb:.0f} MB after them: {report.oversize_ratio:.2f} x "
          f"(at most {OVERSIZE_RSS_RATIO:g} x)")
    return 0 if report.ok else 1


if __name__ == "__main__":
    sys.exit(main())
