"""The committed campaign files: each loads, and the runs two of them share stay the same."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from snakebot.master.campaign import load_campaign

CAMPAIGNS = Path(__file__).resolve().parents[2] / "experiments" / "campaigns"


@pytest.mark.parametrize("path", sorted(CAMPAIGNS.glob("*.toml")), ids=lambda p: p.stem)
def test_every_committed_campaign_file_loads_with_its_cases(path):
    campaign = load_campaign(path)
    assert campaign.cases and campaign.spec.results


@pytest.mark.parametrize("blind_file, stage2_file", [
    ("range-finders.toml", "bloat-transposition-stage2.toml"),
    ("range-finders-paper.toml", "bloat-transposition-paper-stage2.toml")])
def test_the_range_finders_sensing_case_is_the_canonical_parsimonious_stage_two_cell(
        blind_file, stage2_file):
    # The range-finders page reads its sensing runs from that cell instead of running them
    # again: the claim holds only while the two configs and seeds are the same.
    blind = load_campaign(CAMPAIGNS / blind_file)
    stage2 = load_campaign(CAMPAIGNS / stage2_file)
    cell = next(case for case in stage2.cases if case.name == "canonical-pbc")
    (case,) = blind.cases
    sensing = case.config.replaced(gp=dataclasses.replace(case.config.gp,
                                                                      sensing=True))
    assert sensing == cell.config
    assert blind.seeds()[0] == stage2.seeds()[0]


def test_the_calibrated_campaigns_run_on_the_calibrated_robot():
    paper = load_campaign(CAMPAIGNS / "emergence-paper.toml").cases[0].config.sim
    assert paper.no_load_speed > 0
    for name in ("bloat-transposition-paper-stage1", "bloat-transposition-paper-stage2",
                 "range-finders-paper", "sidewinding-map", "terrain-paper", "damage-paper",
                 "damage-robust-paper", "islands-paper"):
        for case in load_campaign(CAMPAIGNS / f"{name}.toml").cases:
            robot = {k: getattr(case.config.sim, k) for k in ("kp", "torque_limit", "armature",
                                                              "damping")}
            assert robot == {k: getattr(paper, k) for k in robot}, (name, case.name)
            assert case.config.sim.no_load_speed > 0, (name, case.name)


def test_the_island_arms_share_one_budget_and_the_single_arm_is_the_emergence_run():
    arms = {case.name: case.config for case in
            load_campaign(CAMPAIGNS / "islands-paper.toml").cases}
    emergence = load_campaign(CAMPAIGNS / "emergence-paper.toml").cases[0].config
    assert arms["single"] == emergence  # its runs repeat the emergence campaign's exactly
    for name in ("ring", "isolated"):
        config = arms[name]
        assert config.islands.count * config.gp.population == emergence.gp.population
        assert config.gp.generations == emergence.gp.generations
        assert config.sim == emergence.sim
    assert arms["ring"].islands.interval == 5 and arms["isolated"].islands.interval == 0
