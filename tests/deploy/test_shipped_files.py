"""Every config and deployment file shipped loads, and every command in them parses."""

from __future__ import annotations

import json
import re
import shlex
import subprocess
from pathlib import Path

import pytest
import zenoh

from snakebot.cli import build_parser
from snakebot.common.config import load_config
from snakebot.common.transport import DEFAULT_CLIENT, DEFAULT_ROUTER
from tests.conftest import ROOT

DEPLOY = ROOT / "deploy"


@pytest.mark.parametrize("path", sorted((DEPLOY / "zenoh").glob("*.json5")), ids=lambda p: p.name)
def test_every_zenoh_config_loads_with_scouting_off_and_explicit_endpoints(path):
    config = zenoh.Config.from_file(str(path))
    mode = json.loads(config.get_json("mode"))
    assert mode in ("router", "client")
    assert json.loads(config.get_json("scouting/multicast/enabled")) is False
    key = "listen/endpoints" if mode == "router" else "connect/endpoints"
    assert json.loads(config.get_json(key))
    assert json.loads(config.get_json("transport/shared_memory/enabled")) is False
    if mode == "router":  # sized for a site's workers, not Zenoh's 1,000 sessions
        assert json.loads(config.get_json("transport/unicast/max_sessions")) >= 10_000


def test_the_built_in_defaults_are_the_shipped_default_files():
    for name, default in (("client.json5", DEFAULT_CLIENT), ("router.json5", DEFAULT_ROUTER)):
        shipped = zenoh.Config.from_file(str(DEPLOY / "zenoh" / name))
        built_in = zenoh.Config.from_json5(json.dumps(default))
        assert json.loads(str(shipped)) == json.loads(str(built_in))


@pytest.mark.parametrize("path", sorted((ROOT / "configs").glob("*.toml")), ids=lambda p: p.name)
def test_every_shipped_run_config_loads(path):
    config = load_config(path)
    assert config.gp.population >= 2


def _snakebot_args(command: str) -> list[str]:
    words = shlex.split(command.replace("${SNAKEBOT_ROUTER}", "tcp/127.0.0.1:7447")
                        .replace("%H", "host").replace("%i", "1"))
    index = next(i for i, w in enumerate(words) if w.endswith("snakebot"))
    return words[index + 1:]


@pytest.mark.parametrize("path", sorted((DEPLOY / "systemd").glob("*.service")),
                         ids=lambda p: p.name)
def test_systemd_units_run_commands_the_cli_accepts(path):
    (line,) = [x for x in path.read_text().splitlines() if x.startswith("ExecStart=")]
    args = build_parser().parse_args(_snakebot_args(line.removeprefix("ExecStart=")))
    assert args.command in ("router", "worker", "master")
    assert "KillSignal=SIGINT" in path.read_text()  # two-stage shutdown starts gently


def test_compose_services_run_commands_the_cli_accepts():
    text = (DEPLOY / "compose.yaml").read_text()
    commands = re.findall(r"command: (\[[^\]]*\])", text, flags=re.S)
    ours = [json.loads(c) for c in commands if '"-c"' not in c]  # the router is zenohd's
    # The master's is a shell line: resume the run if it exists, else start it.
    ours += [shlex.split(line.split(";")[0]) for line in
             re.findall(r"exec snakebot (master [^;]*?)(?:;|$)", " ".join(text.split()))]
    assert [args[0] for args in ours] == ["worker", "dashboard", "master", "master"]
    for args in ours:
        build_parser().parse_args(args)
    assert "eclipse/zenoh" in text


def test_dockerfile_copies_only_what_exists():
    for line in (DEPLOY / "Dockerfile").read_text().splitlines():
        if line.startswith("COPY "):
            for source in line.split()[1:-1]:
                assert (ROOT / source).exists(), source


def test_start_script_is_valid_bash_and_uses_real_commands():
    script = DEPLOY / "start-local.sh"
    subprocess.run(["bash", "-n", str(script)], check=True)
    text = script.read_text()
    for command in ("router --listen", "worker --id", "master --connect"):
        assert command in text
    assert Path(script).stat().st_mode & 0o111


@pytest.mark.parametrize("path", sorted((ROOT / "experiments" / "campaigns").glob("*.toml")),
                         ids=lambda p: p.name)
def test_every_shipped_campaign_loads_with_all_its_cases(path):
    from snakebot.master.campaign import load_campaign

    campaign = load_campaign(path)
    assert campaign.cases and campaign.spec.results.startswith("docs/experiments/")
    assert campaign.spec.runs_dir.startswith("runs/")  # run directories stay out of git


def test_the_worker_unit_instances_the_docs_enable_are_the_cpus_they_pin():
    unit = (DEPLOY / "systemd" / "snakebot-worker@.service").read_text()
    assert "CPUAffinity=%i" in unit  # instance N runs on CPU N, so CPUs count from 0
    for text in (unit, (DEPLOY / "README.md").read_text()):
        ranges = re.findall(r"snakebot-worker@\{(\d+)\.\.(\d+)\}", text)
        assert ranges and all(first == "0" for first, _last in ranges)
