"""The dashboard's web server (aiohttp) and its Zenoh follower.

The page (``static/``: HTML, JavaScript and CSS shipped with the package, nothing fetched
from elsewhere) polls ``/api/state`` once a second and asks ``/api/gait?run=NAME`` for the
animation when a run's best program changes. The server runs its own event loop in a
thread, so a master can serve its own dashboard beside its run.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import threading
from importlib import resources
from typing import Any

import zenoh
from aiohttp import web

from snakebot.analysis.dashboard.gait_view import gait_view
from snakebot.analysis.dashboard.state import DashboardState
from snakebot.common.live import HISTORY_TIMEOUT_S, history_selector, live_selector
from snakebot.common.protocol import PREFIX
from snakebot.common.transport import direct_callback
from snakebot.problems import PROBLEMS
from snakebot.worker.model import ModelCache

STATIC = resources.files("snakebot.analysis.dashboard") / "static"
_TYPES = {".html": "text/html", ".js": "text/javascript", ".css": "text/css",
          ".png": "image/png"}
GAIT_CACHE = 16  # gait views kept (by program id)


class LiveFollower:
    """Feeds a :class:`DashboardState` from the live key space, for one ``with`` block.

    On entry it subscribes, then asks every run on the router for its history (a run that
    started before the dashboard shows from its generation 0); a run first heard of later
    is asked the same. Each ask is a query with a timeout, on a thread of its own, so
    neither Zenoh's threads nor the page wait for it.
    """

    def __init__(self, session: zenoh.Session, state: DashboardState,
                 prefix: str = PREFIX) -> None:
        self._session = session
        self._state = state
        self._prefix = prefix
        self._subscriber: zenoh.Subscriber | None = None

    def __enter__(self) -> LiveFollower:
        self._subscriber = self._session.declare_subscriber(
            live_selector(self._prefix), direct_callback(self._on_sample))
        self._ask("**")
        return self

    def __exit__(self, *exc: object) -> None:
        if self._subscriber is not None:
            self._subscriber.undeclare()
            self._subscriber = None

    def _on_sample(self, sample: zenoh.Sample) -> None:
        new_run = self._state.apply_payload(sample.payload.to_bytes())
        if new_run is not None:
            self._ask(new_run)

    def _ask(self, run: str) -> None:
        threading.Thread(target=self._history, args=(run,), daemon=True,
                         name="dashboard-history").start()

    def _history(self, run: str) -> None:
        with contextlib.suppress(zenoh.ZError):  # the session closed under the query
            for reply in self._session.get(history_selector(run, self._prefix),
                                           timeout=HISTORY_TIMEOUT_S):
                if reply.ok is not None:
                    self._state.apply_payload(reply.ok.payload.to_bytes())


class _Gaits:
    """Gait views by program id, computed once each off the event loop."""

    def __init__(self) -> None:
        self._models = ModelCache()
        self._views: dict[str, dict[str, Any]] = {}
        self._lock = threading.Lock()

    def view(self, best: dict[str, Any]) -> dict[str, Any]:
        key = str(best.get("id"))
        with self._lock:
            if key in self._views:
                return self._views[key]
            view: dict[str, Any]
            problem = PROBLEMS.get(str(best.get("problem")))
            if problem is None or not problem.views().gait_view:
                view = {"error": "the gait view draws Snakebot programs only"}
            else:
                view = gait_view(best["xml"], best.get("config_toml", ""), self._models)
            view = {**view, "id": key, "fitness": best.get("fitness"),
                    "generation": best.get("generation")}
            if len(self._views) >= GAIT_CACHE:
                self._views.pop(next(iter(self._views)))
            self._views[key] = view
            return view


def make_app(state: DashboardState) -> web.Application:
    """The dashboard's aiohttp application over ``state``."""
    gaits = _Gaits()
    simulator = concurrent.futures.ThreadPoolExecutor(1, thread_name_prefix="dashboard-gait")

    async def page(request: web.Request) -> web.Response:
        return _static("index.html")

    async def static(request: web.Request) -> web.Response:
        return _static(request.match_info["name"])

    async def api_state(request: web.Request) -> web.Response:
        loop = asyncio.get_running_loop()
        await loop.run_in_executor(None, state.refresh)
        return web.json_response(state.snapshot())

    async def api_gait(request: web.Request) -> web.Response:
        best = state.best_program(request.query.get("run", ""))
        if best is None:
            return web.json_response({"error": "no such run, or no best program yet"},
                                     status=404)
        loop = asyncio.get_running_loop()
        return web.json_response(await loop.run_in_executor(simulator, gaits.view, best))

    async def close_simulator(app: web.Application) -> None:
        simulator.shutdown(wait=False, cancel_futures=True)

    app = web.Application()
    app.add_routes([web.get("/", page), web.get("/static/{name}", static),
                    web.get("/api/state", api_state), web.get("/api/gait", api_gait)])
    app.on_cleanup.append(close_simulator)
    return app


def _static(name: str) -> web.Response:
    suffix = name[name.rfind("."):] if "." in name else ""
    if "/" in name or name.startswith(".") or suffix not in _TYPES:
        raise web.HTTPNotFound()
    path = STATIC / name
    if not path.is_file():
        raise web.HTTPNotFound()
    return web.Response(body=path.read_bytes(), content_type=_TYPES[suffix])


class DashboardServer:
    """The web server in a thread of its own, for one ``with`` block.

    Args:
        state: What the page shows.
        host: Address to listen on (loopback by default: the page is read-only but not
            meant for the open network).
        port: Port; 0 picks a free one (see ``url``).

    Raises:
        OSError: On entry, when the port cannot be bound (in use, not allowed).
    """

    def __init__(self, state: DashboardState, host: str = "127.0.0.1", port: int = 8050) -> None:
        self._state = state
        self._host = host
        self._port = port
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._loop.run_forever, name="dashboard",
                                        daemon=True)
        self._runner: web.AppRunner | None = None
        self.url = ""

    def __enter__(self) -> DashboardServer:
        self._thread.start()
        future = asyncio.run_coroutine_threadsafe(self._start(), self._loop)
        try:
            self.url = future.result(timeout=30)
        except BaseException:
            self._stop_loop()
            raise
        return self

    async def _start(self) -> str:
        self._runner = web.AppRunner(make_app(self._state), access_log=None)
        await self._runner.setup()
        site = web.TCPSite(self._runner, self._host, self._port)
        await site.start()
        host, port = self._runner.addresses[0][:2]
        return f"http://{host}:{port}/"

    def __exit__(self, *exc: object) -> None:
        if self._runner is not None:
            asyncio.run_coroutine_threadsafe(self._runner.cleanup(), self._loop).result(30)
        self._stop_loop()

    def _stop_loop(self) -> None:
        self._loop.call_soon_threadsafe(self._loop.stop)
        self._thread.join(timeout=30)
        self._loop.close()
