"""``make bench-docs``: docs/benchmarks.md from the last ``make bench`` (bench/results.json).

``make bench`` measures and writes ``bench/results.json`` only (and prints the table);
this renders the tracked page from it, so a benchmark run never rewrites a tracked file
unless asked.

Usage: ``python bench/report.py [--results bench/results.json] [--out docs/benchmarks.md]``
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results.json"
PAGE = ROOT / "docs" / "benchmarks.md"


def _later_sections(results: dict) -> str:
    """A sentence naming the sections measured on another day than the whole run."""
    later: dict[str, list[str]] = {}
    for name, day in results.get("measured_on", {}).items():
        if day != results["date"]:
            later.setdefault(day, []).append(name)
    if not later:
        return ""
    return " Measured again since (`make bench ONLY=...`): " + "; ".join(
        f"{', '.join(sorted(names))} on {day}" for day, names in sorted(later.items())) + "."


def render(results: dict) -> str:
    """The benchmarks page (Markdown) of one ``make bench`` run's results."""
    physics, evolve, deap = results["physics"], results["evaluators"], results["deap"]
    worlds, steps_sweep, hexapod = results["worlds"], results["timestep"], results["hexapod"]
    rates = evolve["evaluations_per_s"]
    generation_s = evolve["generation_s_2_zenoh_workers"]
    rounds = results.get("rounds", 3)
    steps = physics["steps_per_trial"]
    lines = [
        "# Benchmarks", "",
        f"`make bench` on {results['date']}: {results['machine']['cpu']}, "
        f"{results['machine']['cores']} cores, Python {results['machine']['python']}, "
        f"MuJoCo {results['machine']['mujoco']}, eclipse-zenoh "
        f"{results['machine']['zenoh']}. The same 200 genotypes (fixed-seed random population "
        f"+ 4 hand-written gaits), 16 s trials of {steps} physics steps; best of "
        f"{rounds} rounds, methods interleaved. A shared machine: ratios measured in one "
        f"run are what counts, and they move by a few percent from run to run."
        + _later_sections(results), "",
        "## Throughput", "",
        "| what | evaluations/s | physics steps/s |", "| --- | --- | --- |",
    ]
    for name, rate in physics["evaluations_per_s"].items():
        lines.append(f"| {name} (one core) | {rate:.2f} | {rate * steps:,.0f} |")
    for name, rate in rates.items():
        if name != "in process":
            lines.append(f"| {name} | {rate:.2f} | {rate * steps:,.0f} |")
    lines.append(f"| DEAP eaSimple + Pool(2) | {deap['evaluations_per_s']:.2f} | "
                 f"{deap['evaluations_per_s'] * steps:,.0f} |")
    lines += ["", "## Targets", "", "| ratio | measured | target | met |",
              "| --- | --- | --- | --- |"]
    for target in results["targets"]:
        value = (f"{target['value']:,.0f}" if target["value"] >= 1000
                 else f"{target['value']:.3f}")
        lines.append(f"| {target['what']} | {value} | {target['target']:g} | "
                     f"{'yes' if target['met'] else 'no'} |")
    lines += ["", "## Environments and sensing", "",
              f"In process, {worlds['genotypes']} of the genotypes, 16 s trials.", "",
              "| environment | evaluations/s | cost relative to flat |", "| --- | --- | --- |"]
    for env, rate in worlds["evaluations_per_s"].items():
        lines.append(f"| {env} | {rate:.2f} | {worlds['cost_relative_to_flat'][env]:.2f} |")
    lines += ["", "A sensing genotype (range finders cast every control step, the program "
              "evaluated in the loop from the reading's leaf to the root) costs "
              + ", ".join(f"{v:.2f} x its sensorless twin on {env}"
                          for env, v in worlds["sensing_cost_relative_to_sensorless"].items())
              + "."]
    lines += ["", "## The timestep lever", "",
              f"{steps_sweep['genotypes']} of the genotypes against a "
              f"{steps_sweep['reference_ms']:g} ms reference step "
              f"({steps_sweep['reference_evaluations_per_s']:.2f} evaluations/s), in process.",
              "", "| step | evaluations/s | failed | moving programs compared | median fitness "
              "error | rank correlation |", "| --- | --- | --- | --- | --- | --- |"]
    for step, row in steps_sweep["candidates"].items():
        lines.append(f"| {step} | {row['evaluations_per_s']:.2f} | {row['failed_share']:.0%} | "
                     f"{row['compared']} | {row['median_relative_error']:.1%} | "
                     f"{row['rank_correlation']:.2f} |")
    lines += ["", "## The hexapod", "",
              f"In process, {hexapod['genotypes']} genotypes of each kind, interleaved, CPU "
              f"time (docs/hexapod.md).", "",
              "| evaluation | evaluations/s | ms each |", "| --- | --- | --- |"]
    for name, rate in hexapod["evaluations_per_s"].items():
        lines.append(f"| {name} | {rate:.1f} | {hexapod['ms_per_evaluation'][name]:.1f} |")
    lines += ["", f"A 10 s walk ({hexapod['physics_steps_per_walk']:,} physics steps) costs "
              f"{hexapod['walk_cost_relative_to_snakebot']:.2f} x a 16 s Snakebot trial."]
    lines += [
        "", "## Run scale", "",
        f"- A generation of 200 on 2 Zenoh workers: {generation_s:.1f} s; an 80-generation "
        f"run: {results['projected_80_generation_run_s'] / 60:.0f} min before the fitness "
        f"cache (elites, copies and duplicates are not simulated again: 25-45% of a "
        f"generation in the flat-ground runs of docs/experiments/).",
        f"- Master CPU per generation: GP (ask + serialise + tell) "
        f"{evolve['master_cpu_s_per_generation_gp'] * 1000:.0f} ms, Zenoh dispatch "
        f"{evolve['master_cpu_s_per_generation_dispatch'] * 1000:.0f} ms.",
        *_long_run_lines(evolve.get("master_cpu_long_run")),
        "- Worker peak RSS: "
        + ", ".join(f"{v:.0f} MB" for v in evolve["worker_peak_rss_mb"].values()) + ".",
        "",
    ]
    lines += endtoend_lines(results.get("endtoend"))
    lines += slowed_host_lines(results)
    if results.get("endtoend") and results["endtoend"].get("rollout_deap"):
        lines += where_the_time_goes(results)
    lines += solver_lines(results.get("solver"))
    lines += pile_lever_lines(results.get("solver-pile"))
    lines += dispatch_lines(results.get("dispatch"))
    lines += referee_lines(results.get("referee"))
    lines += warp_lines(results.get("warp"))
    lines += TRIED
    return "\n".join(lines)


def _rates(rates: list[float]) -> str:
    return ", ".join(f"{rate:.2f}" for rate in rates)


def _long_run_lines(run: dict | None) -> list[str]:
    """The master's per-generation work late in a long run, files included."""
    if not run:
        return []
    return [
        f"- The master's whole generation outside dispatch (GP, log, best program, "
        f"checkpoint) in a {run['generations']}-generation run of "
        f"{run.get('population', 200)} with an instant "
        f"evaluator: {run['first_10_s'] * 1000:.0f} ms of CPU a generation over the first "
        f"10, {run['last_10_s'] * 1000:.0f} ms over the last 10 ({run['last_10_wall_s'] * 1000:.0f}"
        f" ms wall; the cache's results, {run['checkpoint_mb']:.0f} MB by then, are appended "
        f"to the checkpoint's journal, not rewritten). Before the journal (2026-12-14, same "
        f"measure): 116 ms early and 400 ms late, the whole cache rewritten and synced every "
        f"generation; at a 7-12 s generation that was 3-5% of it with the workers idle."]


def endtoend_lines(end: dict | None) -> list[str]:
    """The end-to-end comparison (bench/bench_endtoend.py), if it was measured."""
    if not end:
        return []
    ours, deap, limit = end["evolve"], end["deap"], end["rollout"]
    deap_limit = end.get("rollout_deap")
    lines = ["## End to end", "",
             f"Population {end['population']}, {end['generations']} generations, 2 workers "
             f"or threads, measured one after the other (bench/bench_endtoend.py)"
             + (f", {end['rounds']} rounds, each rate the best of its measurements (evolve "
                f"{_rates(end['evolve_rates'])}, DEAP {_rates(end['deap_rates'])}, limit "
                f"{_rates(end['rollout_rates'])}"
                + (f" and {_rates(end['rollout_deap_rates'])}" if deap_limit else "")
                + " simulations/s: the host's speed drifts)" if end.get("rounds") else "")
             + ".", "",
             "| what | simulations | seconds | simulations/s |", "| --- | --- | --- | --- |",
             f"| `snakebot evolve`, start-up included | {ours['simulations']} | "
             f"{ours['wall_s']:.1f} | {ours['evaluations_per_s']:.2f} |",
             f"| `snakebot evolve`, its generations only | {ours['simulations']} | | "
             f"{ours['evaluations_per_s_generations_only']:.2f} |",
             f"| DEAP eaSimple + Pool(2), our operators, after the pool started | "
             f"{deap['simulations']} | {deap['wall_s']:.1f} | {deap['evaluations_per_s']:.2f} |"]
    if deap_limit:
        lines += [f"| mujoco.rollout, 2 threads, {limit['genotypes']} of the genotypes evolve "
                  f"simulated | {limit['genotypes']} | {limit['wall_s']:.1f} | "
                  f"{limit['evaluations_per_s']:.2f} |",
                  f"| mujoco.rollout, 2 threads, {deap_limit['genotypes']} of the genotypes "
                  f"DEAP simulated | {deap_limit['genotypes']} | {deap_limit['wall_s']:.1f} | "
                  f"{deap_limit['evaluations_per_s']:.2f} |", "",
                  f"Ratios: evolve / rollout on its genotypes {end['evolve_to_rollout']:.3f} "
                  f"(its generations only: {end['evolve_generations_to_rollout']:.3f}); DEAP "
                  f"/ rollout on its genotypes {end['deap_to_rollout']:.3f}; evolve / DEAP "
                  f"{end['evolve_to_deap']:.3f} in simulations/s, "
                  f"{end['evolve_to_deap_per_physics']:.3f} per unit of physics (the first "
                  f"ratio over the second: the two loops breed different populations, and "
                  f"their simulations cost "
                  f"{limit['evaluations_per_s'] / deap_limit['evaluations_per_s']:.2f} x as "
                  f"much time for DEAP's as for evolve's, on the same rollout)."]
    else:  # results from before the limit was measured on each loop's own genotypes
        lines += [f"| mujoco.rollout, 2 threads, the run's final population | "
                  f"{limit['genotypes']} | {limit['wall_s']:.1f} | "
                  f"{limit['evaluations_per_s']:.2f} |", "",
                  f"Ratios: evolve / rollout {end['evolve_to_rollout']:.3f} (its generations "
                  f"only: {end['evolve_generations_to_rollout']:.3f}); evolve / DEAP "
                  f"{end['evolve_to_deap']:.3f}."]
    lines += ["", f"For the same {end['generations']} generations of {end['population']}, "
              f"`snakebot evolve` took {ours['wall_s']:.1f} s start-up included and DEAP's "
              f"loop {deap['wall_s']:.1f} s after its pool started "
              f"({deap['wall_s'] / ours['wall_s']:.2f} x as long): evolve ran "
              f"{deap['simulations'] - ours['simulations']} fewer simulations (its fitness "
              f"cache: a program met before, or twice in a generation, is not simulated "
              f"again), which the simulations/s ratios do not count; the target is the "
              f"ratio in simulations/s"
              f"{', and it is met' if end['evolve_to_deap'] >= 1.0 else ', and it is not met'}"
              f".", ""]
    return lines


SLOWED_HOST = 0.85  # the 2-thread limit under this share of twice the one-core rollout


def slowed_host_lines(results: dict) -> list[str]:
    """A warning when the end-to-end section ran on a slowed host: its 2-thread rollout well
    under twice the one-core rollout of the throughput section (the same kind of
    genotypes, a few percent apart when the host is steady; a shared host can lose a core
    to its neighbours for minutes)."""
    end, physics = results.get("endtoend"), results.get("physics")
    if not (end and physics):
        return []
    share = end["rollout"]["evaluations_per_s"] / (
        2 * physics["evaluations_per_s"]["mujoco.rollout"])
    if share >= SLOWED_HOST:
        return []
    return [f"**Measured on a slowed host, not to be trusted:** the 2-thread limit of this "
            f"section ran at {share:.2f} of twice the one-core `mujoco.rollout` of the "
            f"throughput table (about 0.96 on a steady host): rerun it alone, `make bench "
            f"ONLY=endtoend`, then `make bench-docs`.", ""]


def _lever_table(candidates: dict) -> list[str]:
    """A levers table: per setting its rate, failures and fidelity to the reference."""
    lines = ["| setting | evaluations/s | failed | moving programs compared | median fitness "
             "error | rank correlation |", "| --- | --- | --- | --- | --- | --- |"]
    for name, row in candidates.items():
        lines.append(f"| {name} | {row['evaluations_per_s']:.2f} | {row['failed_share']:.0%} "
                     f"| {row['compared']} | {row['median_relative_error']:.1%} | "
                     f"{row['rank_correlation']:.2f} |")
    return lines


def solver_lines(solver: dict | None) -> list[str]:
    """The physics settings table (bench/bench_physics.py), if it was measured."""
    if not solver:
        return []
    lines = ["## The physics settings lever", "",
             f"{solver['programs']} programs (the hand-written gaits, the emergence "
             f"best-of-run programs, random genotypes), 16 s on flat ground, in process, "
             f"against the default model at a {solver['reference_ms']:g} ms step "
             f"({solver['reference_evaluations_per_s']:.2f} evaluations/s); each row changes "
             f"one MuJoCo option of the default 8 ms model (bench/bench_physics.py).", "",
             *_lever_table(solver["candidates"])]
    return [*lines, ""]


def pile_lever_lines(pile: dict | None) -> list[str]:
    """The pile's levers against its 2 ms reference (bench_physics.measure_pile)."""
    if not pile:
        return []
    lines = ["## The levers in the pile", "",
             f"The pile costs most of all worlds (108 loose boxes: about 470 contacts and 682 "
             f"degrees of freedom a step). {pile['programs']} programs (the hand-written gaits, "
             f"the emergence best-of-run programs, random genotypes), 16 s in the pile, "
             f"in process, against the pile at a {pile['reference_ms']:g} ms step "
             f"({pile['reference_evaluations_per_s']:.2f} evaluations/s). The 5 and 10 ms "
             f"rows are the timestep noise a lever must stay within (bench/bench_physics.py).",
             "", *_lever_table(pile["candidates"])]
    reference = pile["reference_hand_written_fitness"]
    moving = [gait for gait, value in reference.items() if value >= 10.0]
    lines += ["", "The hand-written gaits that move in the pile, fitness:", "",
              "| setting | " + " | ".join(moving) + " |",
              "| --- |" + " --- |" * len(moving),
              f"| {pile['reference_ms']:g} ms reference | "
              + " | ".join(f"{reference[gait]:.1f}" for gait in moving) + " |"]
    for name, row in pile["candidates"].items():
        lines.append(f"| {name} | " + " | ".join(
            f"{row['hand_written_fitness'][gait]:.1f}" for gait in moving) + " |")
    return [*lines, ""]


def dispatch_lines(dispatch: dict | None) -> list[str]:
    """The dispatcher's ceiling section (bench/bench_dispatch.py), if it was measured."""
    if not dispatch:
        return []
    lines = ["## The dispatcher's ceiling", "",
             f"One master, one router and K fake workers that answer at once (one process "
             f"holding K Zenoh sessions), {dispatch['jobs']} genotypes per evaluation, best of "
             f"{dispatch['rounds']} rounds; master CPU is the master process's own "
             f"(user + system) per job.", "",
             "| K workers | protocol | genotypes per query | jobs/s | master CPU per job |",
             "| --- | --- | --- | --- | --- |"]
    for row in dispatch["rows"]:
        lines.append(f"| {row['workers']:,} | v{row['protocol']} | {row['batch']} | "
                     f"{row['jobs_per_s']:,.0f} | {row['master_cpu_us_per_job']:.0f} us |")
    if dispatch.get("core"):
        lines += ["", "The dispatch core's own bookkeeping (no Zenoh, workers that answer at "
                      "once, one job per query), CPU per job: "
                  + ", ".join(f"{row['core_cpu_us_per_job']:.1f} us with {row['workers']:,} "
                              f"workers" for row in dispatch["core"]) + "."]
    return [*lines, ""]


def warp_lines(warp: dict | None) -> list[str]:
    """The batch engine against the CPU engine (bench/bench_warp.py), if it was measured."""
    if not warp or "skipped" in warp:
        return []
    speed = warp["speed"]
    lines = [WARP_HEADING, "",
             f"`make bench ONLY=warp` (bench/bench_warp.py) on **{warp['device']}**; its "
             f"kernels took {warp['kernels_s']:.0f} s to compile or load. Speed: "
             f"{speed['trial_s']:g} s trials of random programs, counted as 16 s trials "
             f"(2,000 physics steps each), beside the CPU engine on one core in the same run "
             f"({speed['cpu_engine_trials_16s_per_s_one_core']:.2f} trials/s):", "",
             "| worlds | seconds | world-steps/s | 16 s trials/s |", "|---|---|---|---|"]
    plain = {r["worlds"]: r for r in (warp.get("speed_without_graphs") or {}).get("rows", [])}
    if plain:  # each physics step replayed as a captured graph, beside it launched
        lines[-2:] = ["| worlds | seconds | world-steps/s | 16 s trials/s (each physics step "
                      "replayed as a captured graph, the default) | the same, each step's "
                      "kernels launched one by one: 16 s trials/s |", "|---|---|---|---|---|"]
    lines += [f"| {r['worlds']} | {r['seconds']:.1f} | {r['world_steps_per_s']:,.0f} | "
              f"{r['trials_16s_per_s']:.2f} |"
              + (f" {plain[r['worlds']]['trials_16s_per_s']:.2f} |" if r["worlds"] in plain
                 else "") for r in speed["rows"]]
    if warp["device"].split(" on ", 1)[-1].startswith("cpu"):
        lines += ["", "On a GPU: not yet measured (no machine with an accelerator has run "
                  "`bench/device_check.sh` for this page). Warp's CPU device is for building "
                  "and testing the path, not for speed."]
    fidelity = warp.get("fidelity")
    if fidelity:
        lines += ["", "Fidelity: whole 16 s trials on the calibrated robot (configs/paper.toml) "
                  "on flat ground, each program on both engines (relative difference: "
                  "|warp - cpu| / max(|cpu|, 1)); and two controls, the CPU engine against "
                  "itself: with each control table rounded to float32 (the batch engine's "
                  "controls: a change of about 1e-7, once, at the inputs), and with its state "
                  "rounded to float32 at every physics step (errors of the size a float32 "
                  "engine makes at every step: the floor such an engine meets on these "
                  "trials):", "",
                  "| programs | n | Spearman | largest relative difference | median | within "
                  "5% | gait classes agreeing | unstable CPU / warp | CPU, float32 controls: "
                  "Spearman, largest, within 5% | CPU, float32 state: Spearman, largest, "
                  "within 5% |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for name in ("random", "evolved", "all"):
            f = fidelity[name]
            worst = f.get("max_relative_at") or {}
            floors = [_floor_text(f.get(key))
                      for key in ("cpu_float32_controls", "cpu_float32_state")]
            lines.append(
                f"| {name} | {f['n']} | {f['spearman']:.3f} | {f['max_relative_difference']:.2f}"
                f" ({worst.get('cpu', 0):.1f} against {worst.get('warp', 0):.1f}) | "
                f"{f['median_relative_difference']:.4f} | {f['share_within_5_percent']:.0%} | "
                f"{f['gait_agreement']:.0%} | {f['unstable_cpu']} / {f['unstable_warp']} | "
                f"{floors[0]} | {floors[1]} |")
        per_set = min(fidelity[name]["spearman"] for name in ("random", "evolved"))
        met = "met" if fidelity["goal_met"] else "not met"
        apart = warp.get("divergence")
        if apart:
            lines += ["", f"When the engines part (median over {apart['programs']} evolved "
                      "programs of the distance between the two trials' centres of mass, "
                      "metres):", "",
                      "| simulated s | " + " | ".join(f"{t:g}" for t in apart["seconds"])
                      + " |", "|---|" + "---|" * len(apart["seconds"]),
                      "| warp against CPU | " + " | ".join(f"{d:.0e}" for d in apart["warp"])
                      + " |",
                      "| CPU float32 state against CPU | "
                      + " | ".join(f"{d:.0e}" for d in apart["cpu_float32_state"]) + " |"]
        sweep = warp.get("sweep")
        if sweep:
            lines += ["", "Solver settings of the device copy (`bench/bench_warp.py --sweep`, the "
                      "random programs; the CPU engine keeps its own):", "",
                      "| setting | Spearman | largest relative difference | within 5% | "
                      "warp seconds |", "|---|---|---|---|---|"]
            lines += [f"| {name} | {row['spearman']:.4f} | {row['max_relative_difference']:.2f} "
                      f"| {row['share_within_5_percent']:.0%} | {row['warp_s']:.0f} |"
                      for name, row in sweep["rows"].items()]
        lines += ["", f"Goal: a rank correlation of {fidelity['goal_spearman']} or more: over "
                  f"all programs {met} ({fidelity['all']['spearman']:.3f}); within each set "
                  f"{'met' if per_set >= fidelity['goal_spearman'] else 'not met'} (lowest "
                  f"{per_set:.3f})."]
        state = [fidelity[name].get("cpu_float32_state") for name in ("random", "evolved")]
        if all(state):
            lines[-1] += (" The CPU engine itself, with float32's errors in its state, reaches "
                          + " and ".join(f"{name} {floor['spearman']:.3f}" for name, floor in
                                         zip(("random", "evolved"), state, strict=True))
                          + ".")
    return [*lines, ""]


def _floor_text(floor: dict | None) -> str:
    """A control's Spearman, largest relative difference and share within 5%, or "-"."""
    if not floor:
        return "-"
    return (f"{floor['spearman']:.3f}, {floor['max_relative_difference']:.2f}, "
            f"{floor['share_within_5_percent']:.0%}")


def referee_lines(referee: dict | None) -> list[str]:
    """The referee's cost (bench/bench_referee.py), if it was measured."""
    if not referee:
        return []
    return ["## The referee's cost", "",
            f"The same run (population {referee['population']}, {referee['generations']} "
            f"generations, 16 s trials, {referee['workers']} local workers) with "
            f"`transport.referee` on and off, best of {referee['rounds']} rounds each: "
            f"{referee['refereed']} trials of the master's own for the workers' "
            f"{referee['simulations']} ({referee['refereed'] / referee['simulations']:.1%}), "
            f"{referee['seconds_on']:.1f} s against {referee['seconds_off']:.1f} s "
            f"({referee['time_ratio']:.2f} x); the logs are the same.", ""]


# Where the end-to-end gap comes from (measured once, by hand: a 3-generation run's process
# times and a cProfile of its master).
def where_the_time_goes(results: dict) -> list[str]:
    """Where evolve loses to the limit, from this run's figures (and the breakdowns by hand
    of 2026-12-14 that no section measures)."""
    end, physics, rates = results["endtoend"], results["physics"], \
        results["evaluators"]["evaluations_per_s"]
    ours = end["evolve"]
    start_up = ours["wall_s"] - ours["simulations"] / ours["evaluations_per_s_generations_only"]
    master = results["evaluators"]["master_cpu_s_per_generation_dispatch"] * 1000
    zenoh_to_pool = rates["zenoh, 2 workers"] / rates["local pool, 2 workers"]
    return [
        f"Where the rest goes. **The limit** is MuJoCo's own loop on 2 threads over 300 of the "
        f"genotypes each loop simulated, all in one call, recording nothing. Until the second "
        f"run of 2026-12-14 it was measured on the final population in calls of 25 trials "
        f"that recorded states and sensors: a call's last trial ran alone on one thread and "
        f"the recording cost 1.5%, which put the limit 5% low, in our favour (evolve / "
        f"rollout read 0.925 against it; the same code would read about 0.88 against this "
        f"one). **The evaluation**: in process, evaluate costs "
        f"{1 - physics['ratio_evaluate_to_bare']:.1%} over the bare rollout (the targets "
        f"table): the sensors recorded at every physics step (about 1.5%: a rollout records "
        f"every step or none, the trial keeps one row in five), the gait measures (1.8 ms, "
        f"1.7%), parsing, compiling and the control table (under 1%), by hand. An open-loop "
        f"trial runs in `mujoco.rollout` since 2026-12-14, 100 control steps a call, "
        f"bit-identical to the step loop (tests/worker/test_trial.py): 2.7-3.1% less CPU a "
        f"trial (CPU time, 40 programs x 4 interleaved rounds; calls of 25 steps recording "
        f"the state too gained 1.4%, and an earlier try of that kind measured none), which "
        f"took evaluate / bare from 0.937 to 0.970 and evolve from 16.9 to 17.7 "
        f"simulations/s in the run that adopted it. **The generations**: "
        f"{end['evolve_generations_to_rollout']:.3f} of "
        f"the limit. On 2 cores with 2 busy workers, every CPU second the master and the "
        f"router take is a worker's: the master's dispatch ({master:.0f} ms of query CPU a "
        f"generation) and GP, the router's forwarding, and the round trip between a reply "
        f"and the next query (about 1 ms a job) put 2 Zenoh workers at {zenoh_to_pool:.3f} "
        f"of our local pool's 2 processes (the throughput table); the generation barrier "
        f"(the last job, then the master's ask, checkpoint and log: about 0.1 s a "
        f"generation) is the rest. **The run**: {start_up:.1f} s of start-up and shutdown "
        f"(router, 2 workers, sessions) in {ours['wall_s']:.0f} s. DEAP's loop runs the same "
        f"evaluate and reaches {end['deap_to_rollout']:.3f} of its limit after its pool "
        f"started: its parent sleeps while the pool works, and its clock starts after the "
        f"start-up. So 0.95 of the limit end to end needs the evaluation's recording and "
        f"gait measures nearly free and no idle worker, and 1.0 x DEAP a master, a router "
        f"and a start-up that cost nothing. Not done: evaluating the next generation's "
        f"first children speculatively while the last jobs run (about 1% at stake, the "
        f"one-result-per-job bookkeeping across batches at risk), and gait measures on "
        f"fewer rows (they would change every recorded gait value).", ""]


# Levers measured once and not adopted (by hand, not from results.json): kept so that
# nobody measures them again without knowing.
WARP_HEADING = "## The batch engine (MuJoCo Warp)"

TRIED = [
    "## Levers tried and not adopted", "",
    "- **Sleeping bodies in `pile`** (MuJoCo's island sleeping, the table of the pile's "
    "levers above, CPU time): at "
    "tolerance 1e-3 or 1e-4, 2.5 to 3x faster, but the rank correlation with the 2 ms "
    "reference falls to 0.56-0.59, against 0.77-0.90 for the 5, 8 and 10 ms steps, and "
    "the sidewinder loses a quarter of its fitness (142-148 against 156-182 at those "
    "steps, 193 at 2 ms; 14 moving programs, so the correlations are rough): probably "
    "because a box that sleeps is immovable until a contact wakes it, so the "
    "robot meets a stiffer pile. At 1e-5 the fidelity is back (0.87) and the gain gone "
    "(1.2x). Not adopted; and even at 3x the pile would cost about 6x flat, not the 3x "
    "asked: with the boxes the same, the levers MuJoCo offers do not reach it.",
    "- **Boxes asleep until touched in `pile`** (MuJoCo's `init` sleep policy on every "
    "loose box, so an untouched box costs nothing; the last two rows of the pile's table; "
    "CPU time): 2.6x faster at tolerance 1e-8 (woken boxes hardly sleep again), 2.7x at "
    "1e-5 (2.9-3.0x in a first measure beside a running campaign); the sidewinder has "
    "about 40 of the 108 boxes awake at its most, a still robot none. Median fitness "
    "error 17-20%, inside the timestep noise "
    "(20-24%), but rank correlation 0.68-0.70 against 0.77-0.83 for the 5 and 10 ms steps "
    "(14 moving programs: a 95% interval of about 0.2-0.9, so not shown worse, not shown "
    "equal), and the coil's fitness 5-9 against 10-13. The pile is chaotic: started from "
    "its settled boxes (their own 1 mm drop done beforehand, nothing asleep) the sidewinder "
    "scores 129 instead of 182 and the coil 3.9 instead of 12.6, so the hand-written gaits "
    "say little about a lever's fidelity there. Not adopted (equal fidelity not shown), "
    "and even adopted the pile would cost about 7x flat, not 3x.",
    "- **The solver in `pile`** (the hand-written gaits, 16 s, one core beside a running "
    "campaign, so +-10%): Newton as it is 3.9 s per evaluation; iterations capped at 5, 10 "
    "or 20, or tolerance 1e-6: 3.6 to 3.7 s (no lever: the steps converge within a few "
    "iterations already); CG 5.9 s, PGS 23.9 s; one Newton iteration 1.0 s but the "
    "undulation diverges and the sidewinder's fitness falls from 182 to 55. The pile's "
    "cost is its 108 loose boxes: 400 contacts and 682 degrees of freedom every step, 62% "
    "of the time in the constraint solver.",
    "- **The Jacobian and the cone in `pile`** (sidewinder, undulation, coil; CPU time, 2 "
    "rounds beside a running campaign, 2026-12-14): MuJoCo's automatic choice is already "
    "the sparse Jacobian at 682 degrees of freedom (7.0 s for the three, sparse forced "
    "7.0-7.7 s); a dense Jacobian takes 49-51 s; elliptic cones 6.6-6.9 s, no faster, and "
    "the sidewinder's fitness falls from 182 to 122.", ""]


def main() -> int:
    """Render the page from the results file."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=RESULTS)
    parser.add_argument("--out", type=Path, default=PAGE)
    args = parser.parse_args()
    if not args.results.exists():
        parser.error(f"{args.results} does not exist: run `make bench` first")
    args.out.write_text(render(json.loads(args.results.read_text())) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
