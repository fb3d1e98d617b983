"""The worker: the pure request handler, and the real process behind its Zenoh key."""

from __future__ import annotations

import dataclasses
import signal
import subprocess

import msgpack
import mujoco
import numpy as np
import pytest

from snakebot.common.genotype import GenotypeLimits
from snakebot.common.protocol import (
    Request,
    decode_replies,
    decode_reply,
    encode_batch_request,
    encode_request,
    worker_eval_key,
)
from snakebot.common.result import Status
from snakebot.common.sim_config import SimConfig
from snakebot.entry import snakebot_command
from snakebot.worker.service import handle_payload, reply_payloads
from snakebot.worker.side import WorkerModels
from tests.common.test_genotype import BILLION_LAUGHS, XXE
from tests.conftest import EXAMPLES, example

SHORT = {"duration": 1.0}
SIMULATOR = f"mujoco {mujoco.__version__}, numpy {np.__version__}"  # what replies name
TRIPOD = (EXAMPLES / "hexapod" / "tripod.xml").read_text(encoding="utf-8")
HEXAPOD_SHORT = {"duration": 4.0}
INCHWORM = (EXAMPLES / "robots" / "inchworm.xml").read_text(encoding="utf-8")


def mjcf_request(model: str, request_id: str = "m") -> bytes:
    return encode_request(Request(request_id, example("sidewinder"),
                                  {"model_xml": model, "duration": 1.0}, problem="mjcf"))


def handle(payload: bytes):
    return decode_reply(handle_payload(payload, "w", WorkerModels(), GenotypeLimits(), 10.0))


def good_request(request_id: str = "r1") -> bytes:
    return encode_request(Request(request_id, example("sidewinder"), SHORT))


BAD_PAYLOADS = {
    "garbage": (b"\x00\x01\xc1 not msgpack", Status.BAD_REQUEST),
    "truncated": (good_request()[:40], Status.BAD_REQUEST),
    "wrong version": (msgpack.packb({"v": 2, "id": "r", "genotype": "", "sim": {}}),
                      Status.BAD_REQUEST),
    "unknown sim key": (encode_request(Request("r", example("zero"), {"gravity": 0})),
                        Status.BAD_REQUEST),
    "absurd trial length": (encode_request(Request("r", example("zero"), {"duration": 1e9})),
                            Status.BAD_REQUEST),
    "xxe": (encode_request(Request("r", XXE, SHORT)), Status.INVALID_GENOTYPE),
    "billion laughs": (encode_request(Request("r", BILLION_LAUGHS, SHORT)),
                       Status.INVALID_GENOTYPE),
    "empty payload": (b"", Status.BAD_REQUEST),
    "unknown problem": (encode_request(Request("r", TRIPOD, {}, problem="octopod")),
                        Status.BAD_REQUEST),
    "hexapod settings key unknown": (encode_request(Request("r", TRIPOD, {"gravity": 0},
                                                            problem="hexapod")),
                                     Status.BAD_REQUEST),
    "cpg sent as a snakebot genotype": (encode_request(Request("r", TRIPOD, SHORT)),
                                        Status.INVALID_GENOTYPE),
    "snakebot genotype sent as a cpg": (encode_request(Request("r", example("zero"),
                                                               HEXAPOD_SHORT,
                                                               problem="hexapod")),
                                        Status.INVALID_GENOTYPE),
    "mjcf model that reads a file": (mjcf_request("<mujoco><include file='/etc/passwd'/>"
                                                  "</mujoco>"), Status.BAD_REQUEST),
    "mjcf model with entities": (mjcf_request(XXE.replace("genotype", "mujoco")),
                                 Status.BAD_REQUEST),
    "mjcf model over its bound": (mjcf_request(INCHWORM + " " * 300_000), Status.BAD_REQUEST),
    "mjcf model without servos": (mjcf_request("<mujoco><worldbody/></mujoco>"),
                                  Status.BAD_REQUEST),
    "mjcf model with no model": (mjcf_request(""), Status.BAD_REQUEST),
}


@pytest.mark.parametrize("name", sorted(BAD_PAYLOADS))
def test_handler_answers_bad_payloads_with_an_error_status(name):
    payload, status = BAD_PAYLOADS[name]
    reply = handle(payload)
    assert reply.result.status is status and reply.result.error


def test_handler_evaluates_a_good_request_and_echoes_its_id():
    reply = handle(good_request("tag-7"))
    assert reply.id == "tag-7" and reply.worker == "w" and reply.result.status is Status.OK


def hexapod_request(request_id: str = "h1") -> bytes:
    return encode_request(Request(request_id, TRIPOD, HEXAPOD_SHORT, problem="hexapod"))


def test_handler_evaluates_a_hexapod_request_under_its_own_settings():
    reply = handle(hexapod_request("hex"))
    assert reply.id == "hex" and reply.result.status is Status.OK
    assert reply.result.facts["gait"] == "tripod"
    assert reply.result.sim_seconds == pytest.approx(4.0)


def test_handler_drives_a_users_robot_sent_in_the_request():
    reply = handle(mjcf_request(INCHWORM, "user"))
    assert reply.id == "user" and reply.result.status is Status.OK
    assert reply.result.facts["gait"] == "moving" and reply.result.fitness > 0


def test_a_request_without_a_problem_field_is_a_snakebot_request():
    old = msgpack.packb({"v": 1, "id": "old", "genotype": example("sidewinder"), "sim": SHORT})
    reply = handle(old)
    assert reply.result.status is Status.OK and reply.result.gait is not None


def test_a_batch_gets_one_reply_per_job_in_order_with_the_same_results_as_singles():
    jobs = [(f"j{i}", example(name)) for i, name in enumerate(("sidewinder", "zero", "coil"))]
    replies = [decode_reply(p) for p in reply_payloads(
        encode_batch_request(jobs, SHORT), "w", WorkerModels(), GenotypeLimits(), 10.0)]
    assert [r.id for r in replies] == ["j0", "j1", "j2"]
    singles = [handle(encode_request(Request(i, g, SHORT))) for i, g in jobs]
    assert [r.result.fitness for r in replies] == [r.result.fitness for r in singles]
    assert all(r.versions == (1, 2, 3) for r in replies)
    assert {r.engine for r in replies} == {SIMULATOR}


def test_a_version_3_batch_of_fast_jobs_gets_one_grouped_reply_with_the_same_results():
    jobs = [(f"j{i}", example(name)) for i, name in enumerate(("sidewinder", "zero", "coil"))]
    single_replies = [decode_reply(p) for p in reply_payloads(
        encode_batch_request(jobs, SHORT), "w", WorkerModels(), GenotypeLimits(), 10.0)]
    (grouped,) = list(reply_payloads(encode_batch_request(jobs, SHORT, version=3), "w",
                                     WorkerModels(), GenotypeLimits(), 10.0, flush_s=60.0))
    replies = decode_replies(grouped)
    assert [r.id for r in replies] == ["j0", "j1", "j2"] and {r.worker for r in replies} == {"w"}
    assert {r.engine for r in replies} == {SIMULATOR}
    assert [r.result for r in replies] == [
        dataclasses.replace(r.result, wall_seconds=g.result.wall_seconds)
        for r, g in zip(single_replies, replies, strict=True)]


def test_a_version_3_batch_sends_what_is_done_once_the_flush_interval_has_passed():
    jobs = [(f"j{i}", example("zero")) for i in range(3)]
    payloads = list(reply_payloads(encode_batch_request(jobs, SHORT, version=3), "w",
                                   WorkerModels(), GenotypeLimits(), 10.0, flush_s=0.0))
    assert [[r.id for r in decode_replies(p)] for p in payloads] == [["j0"], ["j1"], ["j2"]]


# A wall bound no evaluation can keep to on any machine (a fast one runs a 16 s trial in under
# 0.05 s, so a bound of 0.05 s let a second job in there).
BOUND_S = 1e-6


def test_a_version_3_batch_cut_at_the_wall_bound_still_sends_the_jobs_it_did():
    jobs = [(f"j{i}", example("sidewinder")) for i in range(5)]
    payloads = list(reply_payloads(encode_batch_request(jobs, {}, version=3), "w",
                                   WorkerModels(), GenotypeLimits(), BOUND_S, flush_s=60.0))
    assert [[r.id for r in decode_replies(p)] for p in payloads] == [["j0"]]


def test_a_batch_stops_after_one_evaluations_wall_bound_and_leaves_the_rest_unanswered():
    jobs = [(f"j{i}", example("sidewinder")) for i in range(5)]
    replies = list(reply_payloads(encode_batch_request(jobs, {}), "w", WorkerModels(),
                                  GenotypeLimits(), BOUND_S))
    assert [decode_reply(p).id for p in replies] == ["j0"]  # the master resubmits j1..j4


def test_a_batch_that_cannot_be_read_gets_a_bad_request_per_readable_job_id():
    payload = msgpack.packb({"v": 2, "jobs": [["a", "<genotype/>"], ["b", 7]], "sim": {}})
    replies = [decode_reply(p) for p in reply_payloads(payload, "w", WorkerModels(),
                                                       GenotypeLimits(), 10.0)]
    assert [(r.id, r.result.status) for r in replies] == [("a", Status.BAD_REQUEST),
                                                         ("b", Status.BAD_REQUEST)]


def test_worker_process_replies_to_every_bad_payload_then_still_evaluates(deployment):
    deployment.start_worker("solo")
    with deployment.session() as session:
        key = worker_eval_key("solo", deployment.prefix)
        ready = deployment.evaluator(session, SimConfig())
        assert ready.wait_for_workers(1, 60.0)
        ready.close()
        for name, (payload, status) in sorted(BAD_PAYLOADS.items()):
            replies = list(session.get(key, payload=payload, timeout=30.0))
            assert len(replies) == 1, name
            reply = decode_reply(replies[0].ok.payload.to_bytes())
            assert reply.result.status is status, name
        (good,) = list(session.get(key, payload=good_request("after"), timeout=30.0))
        reply = decode_reply(good.ok.payload.to_bytes())
        assert reply.id == "after" and reply.result.status is Status.OK
        (walked,) = list(session.get(key, payload=hexapod_request("walk"), timeout=30.0))
        reply = decode_reply(walked.ok.payload.to_bytes())  # the same worker, both problems
        assert reply.id == "walk" and reply.result.facts["gait"] == "tripod"


def test_worker_stops_cleanly_on_the_first_sigint(deployment):
    process = deployment.start_worker("quitter")
    with deployment.session() as session:
        watcher = deployment.evaluator(session, SimConfig())
        assert watcher.wait_for_workers(1, 60.0)
        process.send_signal(signal.SIGINT)
        assert process.wait(timeout=30) == 0
        watcher.close()


def test_worker_with_an_unreachable_router_exits_with_a_clear_message():
    proc = subprocess.run(snakebot_command("worker", "--id", "lonely", "--connect",
                                           "tcp/127.0.0.1:1", "--set",
                                           "transport.connect_patience_s=1.0"),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 3
    assert "cannot open a Zenoh session" in proc.stderr and "Traceback" not in proc.stderr
    assert "nothing accepts connections at 127.0.0.1:1" in proc.stderr
