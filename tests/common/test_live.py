"""The live key space's names and messages (common/live.py)."""

from __future__ import annotations

import math

import pytest

from snakebot.common import live


def test_run_label_turns_parts_into_key_chunks_without_wildcards():
    assert live.run_label("terrain", "seed-7") == "terrain/seed-7"
    label = live.run_label("runs", "a*b$c#?d")
    assert "*" not in label and "$" not in label and "#" not in label and "?" not in label
    assert live.run_label("", "") == "_"


def test_run_key_names_the_kind_and_refuses_others():
    assert live.run_key("x/seed-1", "best", "p") == "p/live/run/x/seed-1/best"
    with pytest.raises(ValueError, match="unknown run message kind"):
        live.run_key("x", "campaign")


def test_messages_read_back_as_written():
    payload = live.encode("generation", {"run": "r", "record": {"generation": 3, "best": 1.5}})
    message = live.decode(payload)
    assert message == {"kind": "generation", "run": "r",
                       "record": {"generation": 3, "best": 1.5}}


@pytest.mark.parametrize("payload, reason", [
    (b"\xff\xfe", "not a JSON message"),
    (b"[1, 2]", "no known 'kind'"),
    (b'{"kind": "rm -rf"}', "no known 'kind'"),
    (b'{"kind": "best"}', "without its name"),
    (b'{"kind": "campaign", "campaign": ""}', "without its name"),
])
def test_a_payload_that_is_no_live_message_is_refused_with_its_reason(payload, reason):
    with pytest.raises(live.LiveMessageError, match=reason):
        live.decode(payload)


def test_non_finite_numbers_become_null_so_that_json_can_carry_them():
    cleaned = live.finite({"a": math.nan, "b": [1.0, math.inf, {"c": -math.inf}], "d": "x"})
    assert cleaned == {"a": None, "b": [1.0, None, {"c": None}], "d": "x"}
    live.encode("workers", {"run": "r", **cleaned})  # allow_nan=False: would raise on NaN
