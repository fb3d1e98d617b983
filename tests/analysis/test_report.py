"""``snakebot report`` on small real runs: figures written, HTML pointing at them."""

from __future__ import annotations

import math
import subprocess
import sys

import pytest
from lxml import html as lxml_html

from snakebot.analysis.stats import computational_effort, success_probability

RUN = ["--workers", "0", "--population", "8", "--generations", "4", "--set", "sim.duration=1.0"]


def snakebot(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "snakebot", *args], capture_output=True,
                          text=True, timeout=300)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("runs")
    for seed in (1, 2):
        assert snakebot("evolve", *RUN, "--seed", str(seed), "--out",
                        str(root / f"r{seed}")).returncode == 0
    return root


def test_report_of_several_runs_writes_the_figures_and_an_html_page_that_shows_them(
        runs, tmp_path):
    out = tmp_path / "report"
    proc = snakebot("report", str(runs / "r1"), str(runs / "r2"), "--out", str(out),
                    "--target", "5")
    assert proc.returncode == 0, proc.stderr
    page = lxml_html.parse(str(out / "index.html")).getroot()
    sources = [img.get("src") for img in page.iter("img")]
    assert {"fitness.png", "size.png", "success.png", "gait-top.png",
            "ground-traces.png"} <= set(sources)
    for source in sources:
        image = out / source
        assert image.exists() and image.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert image.stat().st_size > 5000
    text = page.text_content()
    assert "GenH =" in text and "Target fitness 5" in text


def test_report_refuses_a_folder_without_runs(tmp_path):
    proc = snakebot("report", str(tmp_path), "--out", str(tmp_path / "out"))
    assert proc.returncode == 2 and "holds no run" in proc.stderr


def test_success_probability_and_koza_effort_follow_their_definitions():
    curves = [[1, 5, 9], [1, 2, 3], [8, 8, 8], [1, 9, 9]]
    probabilities = success_probability(curves, target=8)
    assert probabilities == [0.25, 0.5, 0.75]
    # I(M, i, 0.99) = M (i + 1) ceil(ln 0.01 / ln(1 - P)): at i = 2, ceil(3.32) = 4 runs.
    effort, at = computational_effort(probabilities, population=10)
    assert (effort, at) == (min(10 * 1 * 17, 10 * 2 * 7, 10 * 3 * 4), 2)
    assert computational_effort([0.0, 0.0], 10) == (float("inf"), -1)


def test_clopper_pearson_matches_published_values_and_fisher_is_exact():
    from snakebot.analysis.stats import clopper_pearson, fisher_exact

    low, high = clopper_pearson(10, 10)
    assert high == 1.0 and low == pytest.approx(0.6915, abs=1e-4)  # (alpha/2)^(1/n)
    low, high = clopper_pearson(0, 10)
    assert low == 0.0 and high == pytest.approx(0.3085, abs=1e-4)
    low, high = clopper_pearson(3, 40)
    assert (low, high) == pytest.approx((0.0157, 0.2039), abs=1e-4)
    # The 2012 paper's extreme cells: 16 of 40 against 3 of 40.
    assert fisher_exact(16, 40, 3, 40) == pytest.approx(2 * 0.000599469, rel=1e-5)  # symmetric
    assert fisher_exact(5, 10, 5, 10) == pytest.approx(1.0)
    with pytest.raises(ValueError):
        clopper_pearson(11, 10)


def test_generation_axes_have_whole_number_ticks_only():
    import matplotlib.pyplot as plt

    from snakebot.analysis.plots import generation_axis

    figure, axis = plt.subplots()
    axis.plot([0, 1, 2], [1.0, 2.0, 3.0])  # three generations: 0.25-steps by default
    generation_axis(axis)
    figure.canvas.draw()
    ticks = [t for t in axis.get_xticks() if 0 <= t <= 2]
    plt.close(figure)
    assert ticks and all(float(t).is_integer() for t in ticks)


def test_a_folder_of_independent_runs_is_several_runs_and_a_half_made_one_is_skipped(
        runs, tmp_path):
    half = runs / "killed-at-start"
    half.mkdir(exist_ok=True)
    (half / "config.toml").write_text((runs / "r1" / "config.toml").read_text())
    out = tmp_path / "report"
    proc = snakebot("report", str(runs), "--out", str(out), "--target", "1e9")
    assert proc.returncode == 0, proc.stderr
    assert f"skipping {half}: no log.jsonl yet" in proc.stderr
    page = lxml_html.parse(str(out / "index.html")).getroot()
    first_table = next(page.iter("table"))
    runs_listed = [row[0].text_content() for row in first_table.iter("tr")][1:]
    assert runs_listed == ["r1", "r2"]  # two runs, not one island run of two islands
    sources = {img.get("src") for img in page.iter("img")}
    assert not any(s.startswith("islands-") for s in sources)
    assert "success.png" not in sources  # nothing succeeded: said, not drawn empty
    assert "No run reached the target 1e+09" in page.text_content()


def test_rank_correlation_gives_ties_their_average_rank():
    from snakebot.analysis.stats import rank_correlation

    assert rank_correlation([1, 2, 3, 4], [10, 20, 30, 40]) == pytest.approx(1.0)
    assert rank_correlation([1, 2, 3, 4], [4, 3, 2, 1]) == pytest.approx(-1.0)
    # ties: ranks (1.5, 1.5, 3, 4) against (1, 2, 3, 4): r = 0.9487 (Spearman with ties)
    assert rank_correlation([5, 5, 6, 7], [1, 2, 3, 4]) == pytest.approx(0.9486833, rel=1e-6)
    assert math.isnan(rank_correlation([2, 2, 2], [1, 2, 3]))
    with pytest.raises(ValueError):
        rank_correlation([1], [1])


def test_block_agreement_test_finds_blocks_that_carry_their_outcome():
    import numpy as np

    from snakebot.analysis.stats import block_agreement_test

    # 8 seeds, each evolving one gait at all 3 levels: every pair agrees, far above chance
    kept = [["a", "a", "a"], ["b", "b", "b"]] * 4
    observed, expected, p = block_agreement_test(kept, np.random.default_rng(0), draws=2000)
    assert observed == 8 * 3
    assert expected < observed
    assert p < 0.01
    # each level the same mix of gaits, shuffled among the seeds: no more agreement than chance
    rng = np.random.default_rng(5)
    mixed = list(zip(*(rng.permutation(["a", "b"] * 4).tolist() for _ in range(3)),
                     strict=True))
    assert block_agreement_test(mixed, np.random.default_rng(0), draws=2000)[2] > 0.05
    again = block_agreement_test(mixed, np.random.default_rng(1), draws=500)
    assert again == block_agreement_test(mixed, np.random.default_rng(1), draws=500)
    with pytest.raises(ValueError):
        block_agreement_test([["a", "b"]], np.random.default_rng(0))
    with pytest.raises(ValueError):
        block_agreement_test([["a", "b"], ["a"]], np.random.default_rng(0))
    with pytest.raises(ValueError):
        block_agreement_test([["a", "b"], ["a", "b"]], np.random.default_rng(0), draws=0)


def test_stratified_rank_correlation_test_permutes_only_within_strata():
    import numpy as np

    from snakebot.analysis.stats import rank_correlation_test, stratified_rank_correlation_test

    rng = np.random.default_rng(0)
    # 3 strata of a low and a high level, the high one succeeding in each: of the 2^3
    # within-stratum orders only the observed one and the full swap reach |rho| = 1
    levels, hits, seeds = [1, 2] * 3, [0, 1] * 3, [1, 1, 2, 2, 3, 3]
    assert stratified_rank_correlation_test(levels, hits, seeds, rng) == pytest.approx(
        (1.0, 2 / 8))
    # one stratum holding every pair is the ordinary test
    first, second = [1, 2, 3, 4], [1, 3, 2, 4]
    assert stratified_rank_correlation_test(first, second, [0] * 4, rng) == pytest.approx(
        rank_correlation_test(first, second, rng))
    # strata that differ only between themselves: within them nothing is correlated
    level = [1, 1, 2, 2, 3, 3, 4, 4]
    outcome = [0, 0, 0, 0, 1, 1, 1, 1]
    assert rank_correlation_test(level, outcome, rng)[1] < 0.05
    assert stratified_rank_correlation_test(level, outcome, level, rng)[1] == 1.0
    # too many orders to enumerate: random ones, one seed one p, near the exact value
    many = list(range(24))
    outcome = [x % 3 for x in many]
    seeds_of = [x // 8 for x in many]  # 3 strata of 8: (8!)^3 orders
    drawn = stratified_rank_correlation_test(many, outcome, seeds_of,
                                             np.random.default_rng(1), draws=2000)
    assert drawn == stratified_rank_correlation_test(many, outcome, seeds_of,
                                                     np.random.default_rng(1), draws=2000)
    assert 0.0 < drawn[1] <= 1.0
    assert stratified_rank_correlation_test([2, 2, 2], [1, 2, 3], [0, 0, 1], rng)[1] == 1.0
    with pytest.raises(ValueError):
        stratified_rank_correlation_test([1, 2, 3], [1, 2, 3], [0, 0], rng)
    with pytest.raises(ValueError):
        stratified_rank_correlation_test([1, 2, 3], [1, 2, 3], [0, 0, 0], rng, draws=0)


def test_rank_correlation_test_is_exact_for_few_pairs_and_its_draws_agree_beyond():
    import numpy as np

    from snakebot.analysis.stats import rank_correlation_test

    rng = np.random.default_rng(0)
    # 5 pairs in order: 2 of the 5! pairings reach |rho| = 1, so p = 1/60 (the tables)
    assert rank_correlation_test([1, 2, 3, 4, 5], [2, 4, 6, 8, 10], rng) == pytest.approx(
        (1.0, 1 / 60))
    # rho = 0.8 from 4 pairs: the identity and the 3 adjacent swaps, each way: 8 of 24
    assert rank_correlation_test([1, 2, 3, 4], [1, 3, 2, 4], rng)[1] == pytest.approx(1 / 3)
    first, second = [0, 1, 1, 2, 3, 3, 5, 6], [8.0, 9.0, 7.5, 11.0, 9.5, 12.0, 10.0, 13.0]
    rho, exact = rank_correlation_test(first, second, rng)
    drawn_rho, drawn = rank_correlation_test(first, second, np.random.default_rng(1),
                                             exact_up_to=7)
    assert drawn_rho == rho
    assert 0.01 < exact < 0.2
    assert drawn == pytest.approx(exact, abs=4 * math.sqrt(exact * (1 - exact) / 20_000))
    again = rank_correlation_test(first, second, np.random.default_rng(1), exact_up_to=7)
    assert again[1] == drawn  # one seed, one p
    assert rank_correlation_test([2, 2, 2], [1, 2, 3], rng) == (pytest.approx(math.nan,
                                                                               nan_ok=True), 1.0)
    with pytest.raises(ValueError):
        rank_correlation_test([1, 2], [1, 2], rng)
    with pytest.raises(ValueError):
        rank_correlation_test([1, 2, 3], [1, 2, 3], rng, draws=0)


def test_block_rank_correlation_test_moves_whole_blocks_so_dependent_pairs_count_once():
    import numpy as np

    from snakebot.analysis.stats import block_rank_correlation_test, rank_correlation_test

    rng = np.random.default_rng(0)
    first, second = [[1, 2], [3, 4], [5, 6]], [[1, 2], [3, 4], [5, 6]]
    # Only the identity of the 3! block orders reaches |rho| = 1 (reversed blocks keep
    # each block's order), so p = 1/6, where 6 independent pairs would give 2/720.
    assert block_rank_correlation_test(first, second, rng) == pytest.approx((1.0, 1 / 6))
    assert rank_correlation_test([1, 2, 3, 4, 5, 6], [1, 2, 3, 4, 5, 6], rng)[1] == (
        pytest.approx(2 / 720))
    singles = [0, 1, 1, 2, 3, 3, 5, 6], [8.0, 9.0, 7.5, 11.0, 9.5, 12.0, 10.0, 13.0]
    assert block_rank_correlation_test([[x] for x in singles[0]], [[y] for y in singles[1]],
                                       rng) == rank_correlation_test(*singles, rng)
    counts = [[0, 1, 1], [2, 2, 3], [1, 0, 0], [4, 3, 5], [2, 3, 2], [6, 5, 4], [3, 3, 1],
              [5, 6, 6]]
    outcomes = [[8.0, 7.0, 9.5], [11.5, 13.0, 9.0], [7.5, 8.0, 6.0], [12.0, 9.0, 10.5],
                [10.0, 8.0, 9.0], [9.0, 11.0, 8.5], [8.0, 10.0, 7.0], [12.5, 11.0, 14.0]]
    rho, exact = block_rank_correlation_test(counts, outcomes, rng)
    drawn_rho, drawn = block_rank_correlation_test(counts, outcomes,
                                                   np.random.default_rng(1), exact_up_to=7)
    assert drawn_rho == rho > 0.5
    assert 0.005 < exact < 0.1
    pooled = [x for block in counts for x in block], [y for block in outcomes for y in block]
    assert rank_correlation_test(*pooled, rng)[1] < exact / 4  # independent pairs: too small
    assert drawn == pytest.approx(exact, abs=4 * math.sqrt(exact * (1 - exact) / 20_000))
    for bad_first, bad_second in [([[1, 2], [3, 4]], [[1, 2], [3, 4]]),
                                  ([[1, 2], [3, 4], [5]], [[1, 2], [3, 4], [5, 6]]),
                                  ([[], [], []], [[], [], []]),
                                  ([[1], [2], [3]], [[1], [2], [3], [4]])]:
        with pytest.raises(ValueError):
            block_rank_correlation_test(bad_first, bad_second, rng)
    with pytest.raises(ValueError):
        block_rank_correlation_test(first, second, rng, draws=0)


def test_mann_whitney_is_exact_for_small_samples_and_symmetric_with_ties():
    from snakebot.analysis.stats import mann_whitney

    # 3 against 3 fully separated: 2 of the C(6, 3) = 20 splits are as extreme (p = 0.1,
    # scipy's exact two-sided value), the least p that 3 against 3 can give.
    assert mann_whitney([1, 2, 3], [4, 5, 6]) == (0.0, pytest.approx(0.1))
    assert mann_whitney([6, 5, 4], [1, 2, 3]) == (9.0, pytest.approx(0.1))
    assert mann_whitney([1, 2, 3, 4, 5], [6, 7, 8, 9, 10])[1] == pytest.approx(2 / 252)
    assert mann_whitney([1, 4, 5], [2, 3, 6])[1] == pytest.approx(1.0)
    u_ab, p_ab = mann_whitney([1, 1, 2], [1, 2, 2])  # ties: half a pair each
    u_ba, p_ba = mann_whitney([1, 2, 2], [1, 1, 2])
    assert u_ab + u_ba == 9 and u_ab == 3.0 and p_ab == pytest.approx(p_ba)
    with pytest.raises(ValueError):
        mann_whitney([], [1.0])


def test_chi_square_survival_matches_the_tables_for_odd_and_even_degrees():
    from snakebot.analysis.stats import chi_square_survival

    # The 5% critical values of the chi-square tables, for 1, 2, 5 and 6 degrees.
    for statistic, degrees in ((3.841, 1), (5.991, 2), (11.070, 5), (12.592, 6)):
        assert chi_square_survival(statistic, degrees) == pytest.approx(0.05, abs=2e-4)
    assert chi_square_survival(0.0, 3) == 1.0
    assert chi_square_survival(2.0, 2) == pytest.approx(math.exp(-1))
    with pytest.raises(ValueError):
        chi_square_survival(1.0, 0)


def test_kruskal_wallis_corrects_for_ties_and_refuses_empty_samples():
    from snakebot.analysis.stats import kruskal_wallis

    # scipy.stats.kruskal's own examples: H = 0.2727, p = 0.6015 without ties, and
    # H = 7.0, p = 0.0302 with them (the tie correction lifts H from 5 to 7).
    h, p = kruskal_wallis([[1, 3, 5, 7, 9], [2, 4, 6, 8, 10]])
    assert h == pytest.approx(0.2727, abs=1e-4) and p == pytest.approx(0.6015, abs=1e-4)
    h, p = kruskal_wallis([[1, 1, 1], [2, 2, 2], [2, 2]])
    assert h == pytest.approx(7.0) and p == pytest.approx(0.0301973834223185)
    assert kruskal_wallis([[3, 3], [3, 3, 3]]) == (0.0, 1.0)
    with pytest.raises(ValueError):
        kruskal_wallis([[1.0, 2.0], []])
    with pytest.raises(ValueError):
        kruskal_wallis([[1.0, 2.0]])


def test_mann_whitney_uses_the_normal_law_beyond_exact_sizes():
    from snakebot.analysis.stats import mann_whitney

    # 12 against 12 (2.7 million splits): |U - 72| = 72, sd = sqrt(300), z = 4.157
    u, p = mann_whitney(list(range(12)), list(range(12, 24)))
    assert u == 0.0 and p == pytest.approx(math.erfc(72 / math.sqrt(300) / math.sqrt(2)))
    assert p < 1e-4


def test_wilcoxon_signed_rank_is_exact_for_paired_runs_and_drops_zero_differences():
    from snakebot.analysis.stats import wilcoxon_signed_rank

    # Darwin's 15 paired differences (scipy.stats.wilcoxon's own example): W = 24,
    # exact two-sided p = 0.041259765625.
    d = [6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75]
    assert wilcoxon_signed_rank(d, [0] * 15) == (24.0, pytest.approx(0.041259765625), 15)
    # ten pairs all one way: 2 of the 1,024 sign assignments are as extreme
    assert wilcoxon_signed_rank(list(range(2, 12)), list(range(1, 11)))[1:] == (
        pytest.approx(2 / 1024), 10)
    # the two equal pairs are dropped; swapping the samples keeps p
    first, second = [1.0, 5.0, 3.0, 9.0, 4.0], [1.0, 2.0, 3.0, 2.0, 7.0]
    w, p, used = wilcoxon_signed_rank(first, second)
    assert used == 3 and wilcoxon_signed_rank(second, first) == (w, p, 3)
    assert wilcoxon_signed_rank([2.0, 2.0], [2.0, 2.0]) == (0.0, 1.0, 0)
    with pytest.raises(ValueError):
        wilcoxon_signed_rank([1.0], [1.0, 2.0])
