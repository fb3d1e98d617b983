"""A user's model with files, over real Zenoh workers: a request carries the model's text
and names its assets by hash; each worker asks the master for the bytes once and then
compiles from memory, and its results are those of the master's own evaluation."""

from __future__ import annotations

import pytest

from snakebot.common.mjcf_config import MjcfConfig, encode_assets
from snakebot.master.dispatch import RetryPolicy, ZenohEvaluator
from snakebot.master.model_files import load_bundle
from snakebot.problems import PROBLEMS
from snakebot.worker.side import WorkerModels, evaluate_document
from tests.conftest import EXAMPLES
from tests.model_folders import model_folder

MJCF = PROBLEMS["mjcf"]
PROGRAMS = [(EXAMPLES / name).read_text() for name in ("sidewinder.xml", "zero.xml")] * 3


@pytest.mark.parametrize("workers", [1, 2])
def test_each_worker_gets_a_bundles_assets_once_and_scores_as_the_master(deployment, tmp_path,
                                                                         workers):
    text, assets = load_bundle(model_folder(tmp_path / "robot"))
    settings = MjcfConfig(model_xml=text, model_assets=encode_assets(assets), duration=0.4)
    assert "model_assets" not in settings.to_map()  # a request names the assets, by hash
    for number in range(workers):
        deployment.start_worker(f"w{number}")
    with deployment.session() as session, ZenohEvaluator(
            session, MJCF, settings, RetryPolicy(60.0, 2), prefix=deployment.prefix,
            notify=lambda line: None, batches=False) as evaluator:
        assert evaluator.wait_for_workers(workers, 60.0)
        first = evaluator.evaluate(PROGRAMS)
        again = evaluator.evaluate(PROGRAMS)
        served = evaluator.assets_served
    local = [evaluate_document(p, MJCF, settings, WorkerModels()) for p in PROGRAMS]
    assert [r.status.value for r in first] == ["ok"] * len(PROGRAMS)
    assert [r.fitness for r in first] == [r.fitness for r in again] == [r.fitness for r in local]
    assert served == len(assets) * workers  # once per worker, not per request
