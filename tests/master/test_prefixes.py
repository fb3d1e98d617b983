"""Shared first stages: which case starts from which, and forked runs equal to whole ones."""

from __future__ import annotations

import json

from snakebot.master.campaign import load_campaign
from snakebot.master.prefixes import FORKED_FROM, SNAPSHOT, donors, first_stage
from tests.master.test_campaign import campaign, summaries
from tests.master.test_stages import untimed

HEADER = """
[campaign]
name = "{name}"
runs = 1
parallel = 2
workers = 2
results = "{root}/results"
runs_dir = "{root}/runs"

[gp]
population = 6
target_fitness = 1e9
stop_at_target = false

[sim]
duration = 0.4
"""


def split(case: str, flat: int, world: str, later: int) -> str:
    """A case of a flat first stage of ``flat`` generations, then ``later`` in ``world``."""
    return f"""
[[case.{case}.stages]]
name = "flat"
generations = {flat}
[[case.{case}.stages]]
name = "{world}"
generations = {later}
carry = "best"
seeds = 2
sim = {{ env = "{world}" }}
"""


def write_campaign(root, name: str, *cases: str) -> str:
    root.mkdir(parents=True, exist_ok=True)
    path = root / "campaign.toml"
    path.write_text(HEADER.format(name=name, root=root) + "".join(cases))
    return str(path)


def test_each_case_starts_from_the_longest_shared_first_stage_no_longer_than_its_own(tmp_path):
    path = write_campaign(
        tmp_path, "splits",
        split("pen-1", 1, "pen", 3), split("pen-3", 3, "pen", 1),
        split("tunnel-1", 1, "tunnel", 3), split("tunnel-3", 3, "tunnel", 1),
        split("pen-2", 2, "pen", 2),
        # A first stage in another world, or one that stops at its target: never shared.
        split("rough", 2, "pen", 2).replace('name = "flat"\n', 'name = "flat"\nsim = '
                                            '{ env = "terrain" }\n', 1),
        split("stopping", 2, "pen", 2).replace('name = "flat"\n', 'name = "flat"\ngp = '
                                               '{ stop_at_target = true }\n', 1))
    cases = [(case.name, case.config) for case in load_campaign(path).cases]
    assert donors(cases) == {"pen-3": ("pen-2", 2), "tunnel-1": ("pen-1", 1),
                             "tunnel-3": ("pen-3", 3), "pen-2": ("pen-1", 1)}
    configs = dict(cases)
    assert first_stage(configs["stopping"]) is None
    assert first_stage(configs["rough"]).key != first_stage(configs["pen-2"]).key


def test_a_run_started_from_another_runs_first_stage_equals_the_run_made_whole(tmp_path):
    shared = write_campaign(tmp_path / "shared", "shared", split("pen-2", 2, "pen", 2),
                            split("pen-3", 3, "pen", 1), split("tunnel-3", 3, "tunnel", 1))
    proc = campaign(shared)
    output, _ = proc.communicate(timeout=600)
    assert proc.returncode == 0, output
    assert "started pen-3/seed-1 from pen-2/seed-1 at the end of its first stage" in output
    assert "started tunnel-3/seed-1 from pen-3/seed-1" in output
    assert "run(s) wait for the first stage of a run still going: 1 of 2 at once" in output
    runs = tmp_path / "shared" / "runs"
    assert json.loads((runs / "pen-3/seed-1" / FORKED_FROM).read_text())["generations"] == 2
    assert (runs / "pen-2/seed-1" / SNAPSHOT / "checkpoint.json").exists()
    # The same cases, each run on its own from generation 0.
    alone = {}
    for name, case in [("pen-3", split("pen-3", 3, "pen", 1)),
                       ("tunnel-3", split("tunnel-3", 3, "tunnel", 1))]:
        proc = campaign(write_campaign(tmp_path / name, "shared", case))
        output, _ = proc.communicate(timeout=600)
        assert proc.returncode == 0 and " from " not in output, output
        alone.update(untimed(summaries(tmp_path / name)))  # the stages' bests hold times too
    together = untimed(summaries(tmp_path / "shared"))
    assert {key: together[key] for key in alone} == alone
    for name in ("pen-3", "tunnel-3"):  # and the programs stage 2 began from, with scores
        kept = f"results/{name}/seed-1.stage-1-seeds.xml"
        assert (tmp_path / "shared" / kept).read_text() == (tmp_path / name / kept).read_text()
    assert [s["name"] for s in alone["tunnel-3/seed-1.json"]["stages"]] == ["flat", "tunnel"]
