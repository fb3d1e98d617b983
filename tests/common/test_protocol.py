"""The msgpack protocol: round trips and refusals on both sides."""

from __future__ import annotations

import msgpack
import pytest

from snakebot.common.protocol import (
    MAX_BATCH_JOBS,
    ProtocolError,
    Request,
    decode_replies,
    decode_reply,
    decode_request,
    decode_requests,
    encode_batch_request,
    encode_grouped_reply,
    encode_reply,
    encode_request,
    request_id_of,
    valid_worker_id,
    worker_id_from_token,
)
from snakebot.common.result import EvalResult, Status


def test_request_and_reply_round_trip():
    request = Request(id="m:1:2:0", genotype="<genotype/>", sim={"duration": 4.0})
    assert decode_request(encode_request(request)) == request
    result = EvalResult(status=Status.OK, fitness=12.5, displacement_m=0.4, heading_deg=88.0,
                        sim_seconds=16.0, wall_seconds=0.05)
    reply = decode_reply(encode_reply("m:1:2:0", result, "w1"))
    assert reply.id == "m:1:2:0" and reply.worker == "w1" and reply.result == result


@pytest.mark.parametrize("payload, message", [
    (b"\xc1garbage", "not valid msgpack"),
    (encode_request(Request("x", "<g/>", {}))[:-5], "not valid msgpack"),
    (msgpack.packb([1, 2, 3]), "not a msgpack map"),
    (msgpack.packb({"v": 2, "id": "x", "genotype": "", "sim": {}}), "version 2"),
    (msgpack.packb({"id": "x", "genotype": "", "sim": {}}), "version None"),
    (msgpack.packb({"v": 1, "id": 5, "genotype": "", "sim": {}}), "id must be a string"),
    (msgpack.packb({"v": 1, "id": "x", "genotype": b"<g/>", "sim": {}}), "XML text"),
    (msgpack.packb({"v": 1, "id": "x", "genotype": "", "sim": [1]}), "sim must be a map"),
])
def test_bad_requests_are_refused_with_a_reason(payload, message):
    with pytest.raises(ProtocolError, match=message):
        decode_request(payload)


def test_bad_replies_are_refused_on_the_master_side():
    good = msgpack.unpackb(encode_reply("x", EvalResult(Status.OK), "w"))
    with pytest.raises(ProtocolError, match="version 9"):
        decode_reply(msgpack.packb({**good, "v": 9}))
    with pytest.raises(ProtocolError, match="lacks"):
        decode_reply(msgpack.packb({k: v for k, v in good.items() if k != "fitness"}))
    for status in ("splendid", ["ok"], 1, None, "OK"):
        with pytest.raises(ProtocolError, match="malformed"):
            decode_reply(msgpack.packb({**good, "status": status}))


def test_ids_of_undecodable_payloads_are_empty_and_worker_ids_are_checked():
    assert request_id_of(b"\xc1") == ""
    assert request_id_of(msgpack.packb({"v": 7, "id": "abc"})) == "abc"
    assert valid_worker_id("host-12") and not valid_worker_id("a/b") and not valid_worker_id("*")
    assert worker_id_from_token("snakebot/worker/w1/0a1b") == ("w1", "0a1b")
    assert worker_id_from_token("snakebot/worker/w1") is None
    assert worker_id_from_token("snakebot/worker/w1/NOTHEX") is None
    assert worker_id_from_token("snakebot/worker/w1/eval") is None


def test_facts_travel_in_the_reply_and_older_replies_without_them_stay_valid():
    result = EvalResult(status=Status.OK, fitness=1.0, facts={"left_pen": True,
                                                               "wall_quarters": 2})
    assert decode_reply(encode_reply("x", result, "w")).result.facts == result.facts
    older = msgpack.unpackb(encode_reply("x", EvalResult(Status.OK), "w"))
    del older["facts"]
    assert decode_reply(msgpack.packb(older)).result.facts == {}


@pytest.mark.parametrize("facts", [[1, 2], 0, "", None, {"x": "t" * 33}, {"x": float("nan")}, {"": 1},
                                   {f"k{i}": 1 for i in range(33)}, {"x": {"nested": 1}}])
def test_malformed_facts_make_a_malformed_reply(facts):
    good = msgpack.unpackb(encode_reply("x", EvalResult(Status.OK), "w"))
    with pytest.raises(ProtocolError, match="malformed"):
        decode_reply(msgpack.packb({**good, "facts": facts}))


def test_gait_measures_travel_in_the_reply_and_bad_ones_are_refused():
    from snakebot.common.gait import GaitMeasures

    gait = GaitMeasures(sidewinding_index=0.9, elongation=0.8, elongated_share=1.0,
                        airborne_share=0.0, ground_contacts=2.0, max_lift_m=0.1,
                        self_overlap=0.0, roll_turns=0.0, power_w=50.0,
                        cost_of_transport=None, gait="sidewinding")
    reply = decode_reply(encode_reply("x", EvalResult(Status.OK, fitness=3.0, gait=gait), "w"))
    assert reply.result.gait == gait
    good = msgpack.unpackb(encode_reply("x", EvalResult(Status.OK, gait=gait), "w"))
    for bad in ({**good["gait"], "gait": "flying"}, {**good["gait"], "power_w": "fast"}, [1]):
        with pytest.raises(ProtocolError, match="malformed"):
            decode_reply(msgpack.packb({**good, "gait": bad}))
    del good["gait"]
    assert decode_reply(msgpack.packb(good)).result.gait is None  # an older worker


def test_a_grouped_reply_round_trips_its_jobs_in_order_under_one_worker():
    results = [("a", EvalResult(Status.OK, fitness=2.0, wall_seconds=0.01)),
               ("b", EvalResult.failure(Status.INVALID_GENOTYPE, "no <genotype>")),
               ("c", EvalResult(Status.OK, fitness=7.5, facts={"left_pen": True}))]
    replies = decode_replies(encode_grouped_reply(results, "w3"))
    assert [(r.id, r.result) for r in replies] == results
    assert {r.worker for r in replies} == {"w3"} and replies[0].versions == (1, 2, 3)


def test_decode_replies_reads_a_one_job_reply_of_every_older_version():
    for version in (1, 2):
        (reply,) = decode_replies(encode_reply("x", EvalResult(Status.OK, fitness=1.0), "w",
                                               version, versions=(1, 2)))
        assert reply.id == "x" and reply.versions == (1, 2)


def test_a_version_3_batch_request_round_trips_and_other_versions_are_no_batches():
    version, requests = decode_requests(encode_batch_request([("a", "<g/>"), ("b", "<h/>")],
                                                             {"duration": 1.0}, version=3))
    assert version == 3 and [r.id for r in requests] == ["a", "b"]
    with pytest.raises(ValueError, match="version 1"):
        encode_batch_request([("a", "<g/>")], {}, version=1)


def _bad_grouped_replies() -> dict[str, dict]:
    good = msgpack.unpackb(encode_grouped_reply([("a", EvalResult(Status.OK))], "w"))
    entry = good["replies"][0]
    return {
        "no replies": {**good, "replies": []},
        "not a list": {**good, "replies": entry},
        "too many": {**good, "replies": [entry] * (MAX_BATCH_JOBS + 1)},
        "entry not a map": {**good, "replies": [entry, [1, 2]]},
        "entry lacks a field": {**good, "replies": [{k: v for k, v in entry.items()
                                                     if k != "fitness"}]},
        "no worker": {k: v for k, v in good.items() if k != "worker"},
        "non-finite": {**good, "replies": [entry, {**entry, "fitness": float("nan")}]},
        "bad status": {**good, "replies": [{**entry, "status": "splendid"}]},
    }


BAD_GROUPED = _bad_grouped_replies()


@pytest.mark.parametrize("name", sorted(BAD_GROUPED))
def test_a_malformed_grouped_reply_is_refused_whole(name):
    with pytest.raises(ProtocolError):
        decode_replies(msgpack.packb(BAD_GROUPED[name]))


def test_a_one_job_reader_refuses_a_grouped_reply():
    good = encode_grouped_reply([("a", EvalResult(Status.OK))], "w")
    with pytest.raises(ProtocolError, match="version 1 or 2"):
        decode_reply(good)


def test_the_workers_simulator_travels_in_both_reply_kinds_and_older_replies_lack_it():
    single = decode_reply(encode_reply("x", EvalResult(Status.OK), "w", engine="mujoco 4.0.1"))
    assert single.engine == "mujoco 4.0.1"
    grouped = decode_replies(encode_grouped_reply([("a", EvalResult(Status.OK)),
                                                   ("b", EvalResult(Status.OK))], "w",
                                                  "mujoco 4.0.1"))
    assert [r.engine for r in grouped] == ["mujoco 4.0.1"] * 2
    assert decode_reply(encode_reply("x", EvalResult(Status.OK), "w")).engine == ""
    for bad in (7, "m" * 1000):
        with pytest.raises(ProtocolError, match="engine"):
            decode_reply(msgpack.packb({**msgpack.unpackb(
                encode_reply("x", EvalResult(Status.OK), "w")), "engine": bad}))
