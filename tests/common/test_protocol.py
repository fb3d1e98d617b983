"""The msgpack protocol: round trips and refusals on both sides."""

from __future__ import annotations

import msgpack
import pytest

from snakebot.common.protocol import (
    ProtocolError,
    Request,
    decode_reply,
    decode_request,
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
