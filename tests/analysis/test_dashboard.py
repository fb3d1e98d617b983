"""The dashboard: its state from run folders, its web API, and the page in a real browser."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import threading
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from snakebot.analysis.dashboard.gait_view import gait_view
from snakebot.analysis.dashboard.server import DashboardServer
from snakebot.analysis.dashboard.state import DashboardState
from snakebot.cli import main
from snakebot.entry import snakebot_command
from tests.conftest import ROOT, example

CHROMIUM, CHROMEDRIVER = shutil.which("chromium"), shutil.which("chromedriver")


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory) -> Path:
    """A real two-generation run, evaluated in process."""
    out = tmp_path_factory.mktemp("runs") / "quick"
    code = main(["evolve", "--workers", "0", "--population", "6", "--generations", "2",
                 "--seed", "3", "--set", "sim.duration=2.0", "--out", str(out)])
    assert code == 0
    return out


def _get(url: str) -> tuple[int, bytes]:
    try:
        with urllib.request.urlopen(url, timeout=60) as reply:
            return reply.status, reply.read()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.read()



def headless_chromium(tmp_path, height: int):
    """Debian's Chromium, headless, with the flags a closed network needs, its console
    log kept."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync",
                 f"--user-data-dir={tmp_path / 'chromium'}", f"--window-size=1280,{height}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)

def test_a_finished_run_folder_is_read_with_its_curves_and_best(finished_run):
    state = DashboardState((finished_run,))
    state.refresh()
    (run,) = state.snapshot()["runs"]
    assert run["generations"] == 2 and run["curves"]["generation"] == [0, 1]
    assert run["best"]["formulas"] and run["best"]["fitness"] > 0
    assert run["workers"] is None  # no live report from files


def test_a_campaign_results_folder_gives_runs_done_and_successes_by_case():
    folder = ROOT / "docs/experiments/terrain-adaptation/results"
    state = DashboardState((folder,))
    state.refresh()
    (campaign,) = state.snapshot()["campaigns"]
    assert campaign["campaign"] == "terrain-adaptation"
    case = campaign["cases"]["terrain"]
    assert case["done"] == len(list((folder / "terrain").glob("seed-*.json")))
    assert 0 <= case["p_low"] <= case["successes"] / case["done"] <= case["p_high"] <= 1


def test_the_gait_view_holds_every_segment_and_the_worlds_obstacles():
    view = gait_view(example("sidewinder"), '[sim]\nduration = 2.0\nenv = "obstacles"\n')
    assert view["status"] == "ok" and view["env"] == "obstacles"
    frames = view["frames"]
    assert len(frames) == 26 and all(len(frame) == 15 for frame in frames)  # 12.5 per s
    assert view["obstacles"] and {o["shape"] for o in view["obstacles"]} <= {
        "box", "sphere", "cylinder", "capsule"}
    assert frames[0] != frames[-1]  # the body moved


@pytest.mark.parametrize("xml, config, message", [
    ("<genotype><oops/></genotype>", "", "best program cannot be read"),
    ("", "[sim\n", "config cannot be read"),
    ("", "[sim]\nduration = -1.0\n", "config cannot be read"),
])
def test_a_bad_program_or_config_gives_a_message_not_a_crash(xml, config, message):
    assert message in gait_view(xml or example("sidewinder"), config)["error"]


def test_the_api_serves_state_gait_and_page_and_refuses_other_paths(finished_run):
    state = DashboardState((finished_run,))
    with DashboardServer(state, port=0) as server:
        status, body = _get(server.url + "api/state")
        assert status == 200
        (run,) = json.loads(body)["runs"]
        status, body = _get(server.url + f"api/gait?run={run['name']}")
        assert status == 200 and len(json.loads(body)["frames"]) > 1
        assert _get(server.url + "api/gait?run=nope")[0] == 404
        status, body = _get(server.url)
        assert status == 200 and b"dashboard.js" in body
        assert _get(server.url + "static/dashboard.js")[0] == 200
        for path in ("static/..%2Fserver.py", "static/server.py", "static/.hidden.js"):
            assert _get(server.url + path)[0] == 404, path


def test_a_taken_port_is_refused_with_a_message(finished_run, capsys):
    with DashboardServer(DashboardState(), port=0) as server:
        port = server.url.rsplit(":", 1)[1].strip("/")
        code = main(["dashboard", str(finished_run), "--port", port])
    assert code == 2 and "choose another --port" in capsys.readouterr().err


def test_the_dashboard_command_needs_something_to_show(capsys, tmp_path):
    assert main(["dashboard"]) == 2
    assert "give run folders" in capsys.readouterr().err
    assert main(["dashboard", str(tmp_path / "missing")]) == 2
    assert "no such folder" in capsys.readouterr().err
    assert main(["dashboard", "--connect", "tcp/127.0.0.1:9", "--zenoh-config",
                 str(tmp_path / "nowhere.json5")]) == 2
    assert "cannot load Zenoh config" in capsys.readouterr().err


@pytest.mark.slow
@pytest.mark.skipif(not (CHROMIUM and CHROMEDRIVER),
                    reason="Debian's chromium and chromium-driver are not installed "
                           "(make test installs them where it may)")
def test_the_page_follows_a_live_run_in_headless_chromium(tmp_path):
    from selenium.webdriver.support.ui import WebDriverWait

    run = subprocess.Popen(  # 1,000 generations: it runs until the test stops it
        snakebot_command("evolve", "--workers", "2", "--population", "12", "--generations",
                         "1000", "--seed", "2", "--set", "sim.duration=4.0", "--set",
                         "sim.env=\"obstacles\"", "--out", str(tmp_path / "live"),
                         "--dashboard", "--port", "0"),
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        url = None
        for line in run.stdout:  # the URL is printed before the first generation
            found = re.search(r"snakebot dashboard: (http://\S+)", line)
            if found:
                url = found.group(1)
                break
        assert url, "the run printed no dashboard URL"
        threading.Thread(target=run.stdout.read, daemon=True).start()  # keep the pipe open
        driver = headless_chromium(tmp_path, 1400)
        try:
            driver.get(url)
            wait = WebDriverWait(driver, 120)
            body = lambda d: d.find_element("tag name", "body")  # noqa: E731
            wait.until(lambda d: int(body(d).get_attribute("data-points") or 0) >= 4)
            wait.until(lambda d: int(body(d).get_attribute("data-frames") or 0) > 1)
            first = int(body(driver).get_attribute("data-frame"))
            wait.until(lambda d: int(body(d).get_attribute("data-frame")) != first)
            wait.until(lambda d: "live" in d.find_element("id", "worker-totals").text)
            assert "GenH" in driver.find_element("id", "formulas").text
            driver.save_screenshot(str(tmp_path / "dashboard.png"))
            if os.environ.get("SNAKEBOT_SCREENSHOT"):  # docs/dashboard.png is made this way
                driver.save_screenshot(os.environ["SNAKEBOT_SCREENSHOT"])
            errors = [entry for entry in driver.get_log("browser")
                      if entry["level"] == "SEVERE"]
            assert errors == []
        finally:
            driver.quit()
    finally:
        run.terminate()
        run.wait(timeout=60)
    assert (tmp_path / "dashboard.png").stat().st_size > 10_000


def test_hostile_live_payloads_are_dropped_and_leave_the_state_usable():
    from snakebot.common.live import encode

    state = DashboardState()
    for payload in (b"\x00\xff", b"{}", b'{"kind": "generation"}', b"[]",
                    encode("generation", {"run": "r", "record": {"generation": "3"}}),
                    encode("generation", {"run": "r", "record": {"generation": True}}),
                    encode("generation", {"run": "r", "record": [1, 2]}),
                    encode("best", {"run": "r", "xml": 42}),
                    encode("campaign", {"campaign": "c", "cases": {"x": {"done": "a"}}}),
                    encode("generation", {"run": "r", "record": {"generation": 2, "best": 1}}),
                    encode("generation", {"run": "r", "record": {"generation": 1, "best": 0}})):
        state.apply_payload(payload)
    assert state.refused == 4
    snapshot = state.snapshot()
    (run,) = snapshot["runs"]
    assert run["curves"]["generation"] == [1, 2] and run["best"] is None
    assert snapshot["campaigns"][0]["cases"] == {}
    json.dumps(snapshot)  # what the page is served


def test_a_hostile_best_program_gives_a_gait_error_not_a_crash(tmp_path):
    from snakebot.common.live import encode

    state = DashboardState()
    deep = "<sin>" * 5000 + "<time/>" + "</sin>" * 5000
    state.apply_payload(encode("best", {"run": "r", "xml": f"<genotype version='1'><horizontal>"
                                        f"{deep}</horizontal><vertical><time/></vertical>"
                                        f"</genotype>", "config_toml": "", "fitness": 1.0}))
    with DashboardServer(state, port=0) as server:
        status, body = _get(server.url + "api/gait?run=r")
    assert status == 200 and "cannot be read" in json.loads(body)["error"]


@pytest.mark.slow
def test_an_island_run_with_its_dashboard_shows_every_island(tmp_path):
    run = subprocess.Popen(  # it runs until the test stops it
        snakebot_command("evolve", "--islands", "2", "--workers", "2", "--population", "6",
                         "--generations", "1000", "--set", "sim.duration=0.4", "--out",
                         str(tmp_path / "islands"), "--dashboard", "--port", "0"),
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        url, second_lines = None, set()
        for line in run.stdout:
            found = re.search(r"snakebot dashboard: (http://\S+)", line)
            url = url or (found.group(1) if found else None)
            # Its generation 0 was published a whole generation ago (two islands' lines may
            # share a line of the pipe: searched anywhere in it).
            second_lines.update(re.findall(r"\[(island-\d)\] gen +1 ", line))
            if url and len(second_lines) == 2:
                break
        threading.Thread(target=run.stdout.read, daemon=True).start()
        assert url, "the run printed no dashboard URL"
        status, body = _get(url + "api/state")
        names = {r["name"] for r in json.loads(body)["runs"] if r["generations"] >= 1}
        assert status == 200 and names == {"islands/island-1", "islands/island-2"}, body[:300]
    finally:
        run.terminate()
        run.wait(timeout=60)


def test_a_repertoire_folder_gives_its_map_with_ranges_and_coverage(tmp_path):
    out = tmp_path / "rep"
    assert main(["repertoire", "--workers", "0", "--set", "sim.duration=1.0", "--set",
                 "map_elites.initial=16", "--set", "map_elites.batch_size=8", "--batches",
                 "2", "--out", str(out)]) == 0
    state = DashboardState((out,))
    state.refresh()
    (found,) = state.snapshot()["maps"]
    assert [d["name"] for d in found["descriptors"]] == ["roll_turns", "resting_share",
                                                         "elongation"]
    assert found["descriptors"][0]["high"] == 12.0 and found["cells"] == 1000
    assert found["elites"] and all(len(e) == 4 for e in found["elites"])
    assert found["batches"] == [0, 1] and found["coverage"][-1] == len(found["elites"]) / 1000


@pytest.mark.slow
@pytest.mark.skipif(not (CHROMIUM and CHROMEDRIVER),
                    reason="Debian's chromium and chromium-driver are not installed "
                           "(make test installs them where it may)")
def test_the_page_shows_a_repertoires_heat_map_while_it_fills(tmp_path):
    from selenium.webdriver.support.ui import WebDriverWait

    out = tmp_path / "rep"
    filling = subprocess.Popen(  # 500 batches: it fills until the test stops it
        snakebot_command("repertoire", "--workers", "0", "--set", "sim.duration=1.0",
                         "--set", "map_elites.initial=16", "--set", "map_elites.batch_size=8",
                         "--batches", "500", "--out", str(out)),
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    server = None
    try:
        while not (out / "archive.csv").exists():  # the first batch's archive
            assert filling.poll() is None, "the repertoire stopped before its first batch"
            threading.Event().wait(0.2)
        server = DashboardServer(DashboardState((out,)), port=0).__enter__()
        driver = headless_chromium(tmp_path, 1600)
        try:
            driver.get(server.url)
            wait = WebDriverWait(driver, 120)
            body = lambda d: d.find_element("tag name", "body")  # noqa: E731
            wait.until(lambda d: int(body(d).get_attribute("data-map-cells") or 0) > 0)
            first = int(body(driver).get_attribute("data-map-cells"))
            wait.until(lambda d: int(body(d).get_attribute("data-map-cells")) > first)
            assert "elites of 1000 cells" in driver.find_element("id", "map-caption").text
            assert not driver.find_element("id", "map-panel").get_attribute("hidden")
            driver.save_screenshot(str(tmp_path / "map.png"))
            errors = [entry for entry in driver.get_log("browser")
                      if entry["level"] == "SEVERE"]
            assert errors == []
        finally:
            driver.quit()
    finally:
        filling.terminate()
        filling.wait(timeout=60)
        if server is not None:
            server.__exit__(None, None, None)
    assert (tmp_path / "map.png").stat().st_size > 10_000
