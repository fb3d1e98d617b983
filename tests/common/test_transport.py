"""Opening sessions: the message names the real cause when a router cannot be used."""

from __future__ import annotations

import json

import pytest
import zenoh

from snakebot.common.config import TransportConfig
from snakebot.common.transport import (
    TransportError,
    client_config,
    free_loopback_endpoint,
    open_session,
    router_config,
)


def test_no_router_at_the_address_asks_whether_the_router_runs():
    endpoint = free_loopback_endpoint()
    with pytest.raises(TransportError) as raised:
        open_session(client_config(TransportConfig(), [endpoint]), "worker w1", patience_s=0.3)
    message = str(raised.value)
    assert message.startswith("worker w1: cannot open a Zenoh session")
    assert f"nothing accepts connections at {endpoint.removeprefix('tcp/')}" in message
    assert "is `snakebot router` running?" in message


def test_a_router_at_its_session_limit_is_named_as_the_cause():
    endpoint = free_loopback_endpoint()
    config = router_config(listen=[endpoint])
    config.insert_json5("transport/unicast/max_sessions", json.dumps(1))
    client = client_config(TransportConfig(), [endpoint])
    with zenoh.open(config), open_session(client_config(TransportConfig(), [endpoint]),
                                          "first"), pytest.raises(TransportError) as raised:
        open_session(client, "worker w2", patience_s=0.3)
    message = str(raised.value)
    assert "a router listens there but refused this session" in message
    assert "session limit" in message and "running?" not in message


def test_the_built_in_configs_are_sized_for_a_site():
    router = router_config()
    assert json.loads(router.get_json("transport/unicast/max_sessions")) == 10_000
    for config in (router, client_config(TransportConfig())):
        assert json.loads(config.get_json("transport/shared_memory/enabled")) is False


def test_zenoh_errors_read_as_sentences_without_rust_paths(tmp_path):
    bad = tmp_path / "bad.json5"
    bad.write_text("{mode: 'client', bogus_key: 1}")
    with pytest.raises(TransportError) as raised:
        client_config(TransportConfig(zenoh_config=str(bad)))
    message = str(raised.value)
    assert "unknown field `bogus_key`" in message and "(line 1, column" in message
    assert ".rs:" not in message and "Message {" not in message
    with pytest.raises(TransportError) as raised:
        client_config(TransportConfig(), ["foo:bar"])
    message = str(raised.value)
    assert "Endpoints must be of the form <protocol>/<address>" in message
    assert ".rs:" not in message and "Json5Err" not in message and "line" not in message
