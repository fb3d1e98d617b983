"""Shared fixtures: real example genotypes, a model cache, short trials."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from snakebot.common.sim_config import SimConfig
from snakebot.worker.model import ModelCache

pytest_plugins = ["tests.zenoh_fixtures"]  # the `deployment` fixture: router + workers

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def models() -> ModelCache:
    """One model cache for the whole session, as a worker would hold."""
    return ModelCache()


@pytest.fixture(scope="session")
def sim() -> SimConfig:
    """The default (paper) trial: 16 s."""
    return SimConfig()


@pytest.fixture(scope="session")
def short_sim() -> SimConfig:
    """A 2 s trial for tests that only need the machinery to run."""
    return dataclasses.replace(SimConfig(), duration=2.0)


def example(name: str) -> str:
    """The text of ``examples/<name>.xml``."""
    return (EXAMPLES / f"{name}.xml").read_text(encoding="utf-8")
