"""A worker's request path, run under ``strace`` by tests/worker/test_opens_no_file.py.

After a warm-up (every module the path imports is loaded, an unrelated model compiled), it
writes ``PROBE-BEGIN`` to its standard error, answers the requests of
:func:`hostile_requests` and one bundled model's request exactly as a Zenoh worker answers
them (``reply_payloads``, with the worker's asset store fetching from an in-memory master),
writes ``PROBE-END``, and prints each reply's status as JSON. The test reads the file system
calls the process made between the two marks.

Usage: ``python -m tests.worker.open_probe MODEL [--unguarded]``; ``--unguarded`` also has
MuJoCo compile one hostile text directly, past the worker's rules, between the marks: the
test's own check that it sees a file being opened.
"""

from __future__ import annotations

import contextlib
import json
import os
import sys
from collections.abc import Collection, Mapping
from pathlib import Path

import mujoco

from snakebot.common.genotype import GenotypeLimits
from snakebot.common.mjcf_config import MjcfConfig
from snakebot.common.protocol import Request, decode_reply, encode_request
from snakebot.master.model_files import load_bundle
from snakebot.worker.service import reply_payloads
from snakebot.worker.side import WorkerModels

ROOT = Path(__file__).resolve().parents[2]
PROGRAM = (ROOT / "examples" / "sidewinder.xml").read_text()
# A real file that every Linux machine has; a request must never make a worker open it.
REAL = "/etc/hostname" if os.path.exists("/etc/hostname") else "/etc/passwd"


def hostile_requests() -> dict[str, str]:
    """Model texts that name files on the worker's disk, by every file attribute."""
    world = "<worldbody><geom size='0.1'/></worldbody>"
    texture = "<texture name='t' type='cube' {}='" + REAL + "'/>"
    cases = {f"texture {a}": "<asset>" + texture.format(a) + "</asset>"
             for a in ("file", "fileright", "fileleft", "fileup", "filedown", "filefront",
                       "fileback")}
    cases |= {"mesh": f"<asset><mesh name='m' file='{REAL}'/></asset>",
              "hfield": f"<asset><hfield name='h' size='1 1 1 1' file='{REAL}'/></asset>",
              "skin": f"<asset><skin file='{REAL}'/></asset>",
              "model": f"<asset><model name='x' file='{REAL}'/></asset>",
              "include": f"<include file='{REAL}'/>",
              "meshdir": "<compiler meshdir='/etc'/><asset><mesh name='m' file='hostname'/></asset>",
              "relative": "<asset><mesh name='m' file='../../etc/hostname'/></asset>"}
    return {name: "<mujoco>" + body + world + "</mujoco>" for name, body in cases.items()}


def request(name: str, sim_map: Mapping[str, object]) -> bytes:
    """A version-1 request of the sidewinder program, its settings' map as given (a hostile
    one is not a valid section: only the worker's reading of it is tested)."""
    return encode_request(Request(name, PROGRAM, dict(sim_map), "mjcf"))


def main() -> int:
    text, assets = load_bundle(Path(sys.argv[1]))
    master: Mapping[str, bytes] = assets

    def fetch(names: Collection[str]) -> dict[str, bytes]:
        return {name: master[name] for name in names if name in master}

    models = WorkerModels(fetch_assets=fetch)
    limits = GenotypeLimits()
    warm = MjcfConfig(model_xml=(ROOT / "examples" / "robots" / "inchworm.xml").read_text(),
                      duration=0.2)
    list(reply_payloads(request("warm", warm.to_map()), "probe", models, limits, 30.0))
    payloads = {name: request(name, {"model_xml": model, "duration": 0.2})
                for name, model in hostile_requests().items()}
    payloads["bundle"] = request("bundle", MjcfConfig(model_xml=text, duration=0.2).to_map())
    os.write(2, b"PROBE-BEGIN\n")
    replies = {name: [decode_reply(r) for r in reply_payloads(payload, "probe", models,
                                                                limits, 30.0)]
               for name, payload in payloads.items()}
    if "--unguarded" in sys.argv:
        with contextlib.suppress(ValueError):
            mujoco.MjModel.from_xml_string(hostile_requests()["mesh"])
    os.write(2, b"PROBE-END\n")
    print(json.dumps({name: [r.result.status.value for r in rs]
                      for name, rs in replies.items()}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
