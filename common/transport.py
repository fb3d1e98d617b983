"""Zenoh sessions for every snakebot process: configs from JSON5, explicit endpoints.

Defaults match ``deploy/zenoh/client.json5`` and ``deploy/zenoh/router.json5``: client mode
(or router mode), multicast scouting off, explicit endpoints. A file given in the config or
on the command line replaces the default; ``--connect``/``--listen`` replace its endpoints.
"""

from __future__ import annotations

import json
import re
import socket
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import zenoh

from snakebot.common.config import TransportConfig

# Shared memory off: our messages are small (a few KB, under Zenoh's 3 KB-or-more shared
# memory threshold for most), and with it on one router takes only about 350 sessions from
# processes on its own machine. Sessions per router: 10,000 instead of Zenoh's 1,000 (each
# worker and each master is one); accept_pending: sessions being opened at once (a site's
# workers starting together).
MAX_SESSIONS = 10_000
ACCEPT_PENDING = 1_000
DEFAULT_CLIENT = {"mode": "client", "scouting": {"multicast": {"enabled": False}},
                  "connect": {"endpoints": ["tcp/127.0.0.1:7447"]},
                  "transport": {"shared_memory": {"enabled": False}}}
DEFAULT_ROUTER = {"mode": "router", "scouting": {"multicast": {"enabled": False}},
                  "listen": {"endpoints": ["tcp/127.0.0.1:7447"]},
                  "transport": {"shared_memory": {"enabled": False},
                                "unicast": {"max_sessions": MAX_SESSIONS,
                                            "accept_pending": ACCEPT_PENDING}}}
REFUSED_HINT = (
    "a router listens there but refused this session: it may be at its session limit "
    "(transport/unicast/max_sessions: Zenoh's default is 1,000; snakebot's router and "
    "deploy/zenoh/router.json5 set 10,000), out of shared-memory room (about 350 sessions "
    "from its own machine when shared memory is on; snakebot's configs turn it off), or it "
    "refused this client's TLS certificate or access-control identity")


QUIET_START_S = 3.0  # a router that is starting up is not worth a message before this
FAST_RETRY_S = 5.0  # retry every 0.25 s at most for this long, then every second


class TransportError(RuntimeError):
    """A Zenoh session that cannot be configured or opened; the message says why."""


_RUST_SOURCE = re.compile(r"\s+at /\S+\.rs:\d+\.?")
_RUST_MESSAGE = re.compile(r'msg: "((?:[^"\\]|\\.)*)"')
_RUST_LOCATION = re.compile(r"line: (\d+), column: (\d+)")


def zenoh_message(error: BaseException, in_file: bool = False) -> str:
    """A Zenoh error as a sentence: its message without Rust's debug wrapping (``Message {
    msg: ... }``) or the source paths of Zenoh's build; for a config file (``in_file``), with
    the line and column of the mistake when Zenoh names them."""
    text = str(error)
    found = _RUST_MESSAGE.search(text)
    message = _RUST_SOURCE.sub("", found.group(1) if found else text).strip()
    message = message.replace('\\"', '"')
    where = _RUST_LOCATION.search(text)
    if in_file and where and found:
        message += f" (line {where.group(1)}, column {where.group(2)})"
    return message


def _load(path: str, default: dict[str, Any]) -> zenoh.Config:
    try:
        if path:
            return zenoh.Config.from_file(path)
        return zenoh.Config.from_json5(json.dumps(default))
    except (zenoh.ZError, OSError, ValueError) as exc:
        raise TransportError(f"cannot load Zenoh config {path or '(built-in)'}: "
                             f"{zenoh_message(exc, in_file=bool(path))}") from None


def _set_endpoints(config: zenoh.Config, key: str, endpoints: Sequence[str]) -> None:
    try:
        config.insert_json5(key, json.dumps(list(endpoints)))
    except (zenoh.ZError, ValueError) as exc:
        raise TransportError(f"bad Zenoh endpoint(s) {list(endpoints)}: "
                             f"{zenoh_message(exc)}") from None


def client_config(transport: TransportConfig, connect: Sequence[str] = ()) -> zenoh.Config:
    """A client session config: the file or default, with ``connect`` endpoints if given."""
    config = _load(transport.zenoh_config, DEFAULT_CLIENT)
    endpoints = list(connect) or list(transport.connect)
    if endpoints:
        _set_endpoints(config, "connect/endpoints", endpoints)
    return config


def router_config(path: str = "", listen: Sequence[str] = ()) -> zenoh.Config:
    """A router config: the file or default, with ``listen`` endpoints if given."""
    config = _load(path, DEFAULT_ROUTER)
    if listen:
        _set_endpoints(config, "listen/endpoints", listen)
    return config


def open_session(config: zenoh.Config, what: str, patience_s: float = 30.0,
                 should_stop: Callable[[], bool] = lambda: False) -> zenoh.Session:
    """Open a session, retrying while the router is not (yet) reachable.

    A client's ``open`` fails at once when no router answers; this retries with a clear
    message until ``patience_s`` has passed.

    Args:
        config: The session config (consumed by a successful open).
        what: Who is connecting, for messages (``worker w1``).
        patience_s: How long to keep trying.
        should_stop: Polled between tries; ``True`` gives up at once.

    Returns:
        The open session (close it, or use it in a ``with``).

    Raises:
        TransportError: When no router answered in time.
    """
    started = time.monotonic()
    deadline = started + patience_s
    delay, told = 0.05, False
    config_text = str(config)
    while True:
        try:
            return zenoh.open(zenoh.Config.from_json5(config_text))
        except zenoh.ZError as exc:
            reason = zenoh_message(exc)
            if time.monotonic() + delay > deadline or should_stop():
                raise TransportError(f"{what}: cannot open a Zenoh session ({reason}); "
                                     f"{why_refused(config_text)}") from None
            if not told and time.monotonic() - started > QUIET_START_S:
                print(f"{what}: waiting for a Zenoh router ({reason})", file=sys.stderr,
                      flush=True)
                told = True
            time.sleep(delay)  # back-off between connection attempts, not synchronisation
            # Short at first (an embedded router is starting: every idle tenth of a second
            # delays the run), then up to 1 s (a router that is down for a while).
            delay = min(delay * 2, 0.25 if time.monotonic() - started < FAST_RETRY_S else 1.0)


def _tcp_endpoints(config_text: str) -> list[tuple[str, int]]:
    """(host, port) of the config's ``connect`` endpoints over TCP or TLS."""
    try:
        endpoints = json.loads(zenoh.Config.from_json5(config_text).get_json(
            "connect/endpoints"))
    except (zenoh.ZError, ValueError):
        return []
    found = []
    for endpoint in endpoints if isinstance(endpoints, list) else []:
        protocol, _, address = str(endpoint).partition("/")
        host, _, port = address.split("#")[0].rpartition(":")
        if protocol in ("tcp", "tls") and port.isdigit():
            found.append((host.strip("[]"), int(port)))
    return found


def why_refused(config_text: str, probe_s: float = 1.0) -> str:
    """The likely cause of a session that would not open: nothing listening at the
    router's address, or a router that accepts connections but refused the session."""
    endpoints = _tcp_endpoints(config_text)
    for host, port in endpoints:
        try:
            with socket.create_connection((host, port), timeout=probe_s):
                return f"{host}:{port}: {REFUSED_HINT}"
        except OSError:
            continue
    where = ", ".join(f"{h}:{p}" for h, p in endpoints) or "the configured endpoints"
    return f"nothing accepts connections at {where}: is `snakebot router` running?"


def direct_callback(callback: Callable[[Any], None], drop: Callable[[], None] | None = None
                    ) -> zenoh.handlers.Callback[Any]:
    """A Zenoh callback run on Zenoh's own thread, not on a new Python thread per call.

    Use it only for callbacks that return at once (ours put an event on a queue); the
    default (``indirect=True``) starts a Python thread per call. ``indirect`` is marked
    unstable in zenoh-python 1.10.
    """
    return zenoh.handlers.Callback(callback, drop, indirect=False)


def free_loopback_endpoint() -> str:
    """A ``tcp/127.0.0.1:PORT`` endpoint on a port that was free a moment ago."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"
