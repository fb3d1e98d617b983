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


def test_the_range_finders_sensing_case_is_the_canonical_parsimonious_stage_two_cell():
    # The range-finders page reads its sensing runs from that cell instead of running them
    # again: the claim holds only while the two configs and seeds are the same.
    blind = load_campaign(CAMPAIGNS / "range-finders.toml")
    stage2 = load_campaign(CAMPAIGNS / "bloat-transposition-stage2.toml")
    cell = next(case for case in stage2.cases if case.name == "canonical-pbc")
    (case,) = blind.cases
    sensing = dataclasses.replace(case.config, gp=dataclasses.replace(case.config.gp,
                                                                      sensing=True))
    assert sensing == cell.config
    assert blind.seeds()[0] == stage2.seeds()[0]
