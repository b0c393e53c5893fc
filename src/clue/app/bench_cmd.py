"""``clue bench tasks`` and ``clue bench paths``: the benchmark harness and the §5.4 path
experiment, with their options (the other ``clue bench`` commands are in
:mod:`clue.app.cli`)."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from clue.app.config_cmd import ConfigFile, SetItems, resolve
from clue.bench.methods import METHOD_NAMES, METHODS
from clue.bench.paths import (
    EXACT_LIMIT,
    PathsConfig,
    run_paths,
    summary_table,
    write_outputs,
)
from clue.bench.store import STORE_FILE, StoreError
from clue.bench.sweep import SweepError
from clue.bench.tasks import Task, TaskError, builtin_tasks, load_tasks
from clue.episode.executor import EpisodeConfig
from clue.llm.base import LLMError, SpecError

if TYPE_CHECKING:
    from rich.console import Console

    from clue.bench.harness import Engine
    from clue.bench.ray_engine import RayEngine
    from clue.bench.records import BenchResults
    from clue.bench.sweep import Model
    from clue.config import ClueConfig

# --address of every command that can run on Ray
RayAddress = Annotated[str | None, typer.Option(
    help="with --engine ray, the cluster to join: auto | ray://HOST:PORT | HOST:PORT "
         "(config bench.address; default: start a local Ray)")]


def _show(results: BenchResults, as_json: bool) -> Console | None:
    """``--json``: the aggregate JSON object, and None; else Tables 1 and 2 on the
    console returned, for the lines that follow them."""
    from rich.console import Console

    from clue.bench.tables import json_summary, print_tables

    if as_json:
        print(json.dumps(json_summary(results), indent=2))
        return None
    console = Console()
    print_tables(results, console)
    return console


def _parse_methods(text: str) -> list[str]:
    known = METHOD_NAMES
    names = [m.strip().lower() for m in text.split(",") if m.strip()]
    if not names:
        raise typer.BadParameter("give at least one method", param_hint="--methods")
    for m in names:
        if m not in known:
            raise typer.BadParameter(f"unknown method {m!r} (have: {', '.join(known)})",
                                     param_hint="--methods")
    return list(dict.fromkeys(names))


def _parse_tasks(text: str | None) -> list[Task]:
    if text is None:
        return builtin_tasks()
    items = [s.strip() for s in text.split(",") if s.strip()]
    if not items:
        raise typer.BadParameter("give at least one task id or file", param_hint="--tasks")
    try:
        tasks = load_tasks(items)
    except TaskError as e:
        raise typer.BadParameter(str(e), param_hint="--tasks") from None
    seen: set[str] = set()
    unique = []
    for t in tasks:
        if t.id not in seen:  # logs and table rows are keyed by (method, task id, seed)
            seen.add(t.id)
            unique.append(t)
    return unique


def default_workers() -> int:
    return max(1, min(4, os.cpu_count() or 1))


def _methods_help() -> str:
    return "comma-separated methods to run: " + "; ".join(
        f"{m.name}: {m.description}" for m in METHODS)


def _models(cfg: ClueConfig) -> list[Model]:
    """The sweep's models from the effective specs (``--llm A,B``, a config file or
    ``--set``), each spec checked by building its backend once, before any episode."""
    from clue.bench.sweep import REPLAY, combine, parse_parts
    from clue.config.build import client_options
    from clue.config.specs import make_llm, make_vlm

    parts = {}
    for name, text in (("llm", cfg.llm.spec), ("vlm", cfg.vlm.spec)):
        try:
            parts[name] = parse_parts(text, name)
            for part in parts[name]:
                if part.mode == REPLAY or part.spec in ("rule", "sim", "manual"):
                    continue
                if name == "llm":
                    make_llm(part.spec, **client_options(cfg, "llm"))
                else:
                    make_vlm(part.spec, **client_options(cfg, "vlm"))
        except (SpecError, LLMError, StoreError) as e:
            raise typer.BadParameter(str(e), param_hint=f"--{name}") from None
    return combine(parts["llm"], parts["vlm"])


def _engine(cfg: ClueConfig, workers: int) -> Engine | None:
    """The engine ``bench.engine`` names (None: the harness's pool, or this process)."""
    if cfg.bench.engine == "pool":
        if cfg.bench.address is not None:
            raise typer.BadParameter("joins a Ray cluster: give --engine ray too",
                                     param_hint="--address")
        return None
    return _ray_engine(cfg, workers)


def _ray_engine(cfg: ClueConfig, workers: int) -> RayEngine:
    from clue.bench.ray_engine import RayEngine

    local = cfg.bench.address is None
    # Local: a Ray of --workers CPUs. On a cluster: its CPUs, or at most --workers at once.
    return RayEngine(address=cfg.bench.address, num_cpus=workers if local else None,
                     cpus_per_episode=cfg.bench.cpus_per_episode,
                     max_in_flight=None if local else cfg.bench.workers)


def tasks_cmd(
    methods: Annotated[str, typer.Option(help=_methods_help())] = ",".join(METHOD_NAMES),
    llm: Annotated[str | None, typer.Option(
        help="rule (offline) or LLM specs, comma-separated: every episode runs with each "
             "(tables per model). record:SPEC keeps each episode's calls beside its log; "
             "replay:DIR answers each episode from the recorded sweep DIR, offline "
             "(config llm.spec; default rule)")] = None,
    vlm: Annotated[str | None, typer.Option(
        help="sim | openai:MODEL | URL#MODEL, comma-separated; record:SPEC and replay:DIR "
             "as for --llm (config vlm.spec; default sim)")] = None,
    tasks: Annotated[str | None, typer.Option(
        help="comma-separated task ids or task files (default: all built-in)")] = None,
    workers: Annotated[int | None, typer.Option(
        min=1, help="episodes at once: worker processes, or a local Ray's CPUs, or at most "
                    "this many on a cluster (config bench.workers; default: min(4, CPUs))"
    )] = None,
    out: Annotated[Path | None, typer.Option(
        help="directory for logs, the results store, tables, CSV and JSON (default "
             "bench_out)")] = None,
    resume: Annotated[Path | None, typer.Option(
        help="go on with the sweep in this folder: the episodes its results store holds "
             "are kept, the rest run (it is the --out)")] = None,
    engine: Annotated[str | None, typer.Option(
        help="pool: worker processes on this machine; ray: one Ray task per episode, "
             "locally or on a cluster (pip install -e '.[ray]'; config bench.engine; "
             "default pool)")] = None,
    address: RayAddress = None,
    budget: Annotated[int | None, typer.Option(
        min=1, help=f"action budget N per episode (config episode.budget; default "
                    f"{EpisodeConfig.budget})")] = None,
    seeds: Annotated[int | None, typer.Option(
        min=1, help="episodes per (method, task): seed 0 is the task as written, later "
                    "seeds reseed the encoder noise and jitter the start pose (config "
                    "bench.seeds; default 1)")] = None,
    as_json: Annotated[bool, typer.Option(
        "--json", help="print only the aggregate JSON object")] = False,
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """Tables 1 and 2 of the paper: every method on every task, SEEDS episodes each, per
    model; resumable (--resume), on a pool or a Ray cluster (--engine)."""
    from rich.console import Console

    from clue.app.methods import run_method
    from clue.bench.harness import run_benchmark
    from clue.outputs import check_output_dir

    cfg = resolve(config, sets, {"llm.spec": llm, "vlm.spec": vlm, "bench.workers": workers,
                                 "episode.budget": budget, "bench.seeds": seeds,
                                 "bench.engine": engine, "bench.address": address})
    method_list = _parse_methods(methods)
    task_list = _parse_tasks(tasks)
    if resume is not None and out is not None and out.resolve() != resume.resolve():
        raise typer.BadParameter(f"names the folder to go on with, and --out {out} is "
                                 "another; give one of them", param_hint="--resume")
    if resume is not None and not (resume / STORE_FILE).is_file():
        raise typer.BadParameter(f"{resume} holds no results store ({STORE_FILE}) to go on "
                                 "with", param_hint="--resume")
    out_dir = resume or out or Path("bench_out")
    models = _models(cfg)
    check_output_dir(out_dir, "--resume" if resume else "--out")  # before hours of episodes
    n_workers = cfg.bench.workers or default_workers()
    runner_engine = _engine(cfg, n_workers)
    n_seeds = cfg.bench.seeds
    err = Console(stderr=True)
    if not as_json:
        n = len(method_list) * len(task_list) * n_seeds * len(models)
        per_model = f" × {len(models)} models" if len(models) > 1 else ""
        where = cfg.bench.engine + (f" at {cfg.bench.address}" if cfg.bench.address else "")
        err.print(f"[bold]{len(method_list)} methods × {len(task_list)} tasks × {n_seeds} "
                  f"seeds{per_model}[/] = {n} episodes, budget {cfg.episode.budget}, "
                  f"{n_workers} workers ({where}), llm={cfg.llm.spec}, vlm={cfg.vlm.spec} "
                  f"-> {out_dir}" + (" (resumed)" if resume else ""), highlight=False)
    try:
        results = run_benchmark(method_list, task_list, runner=run_method, config=cfg,
                                workers=n_workers, out_dir=out_dir, progress=not as_json,
                                console=err, models=models, engine=runner_engine,
                                resume=resume is not None)
    except (SweepError, StoreError) as e:
        raise typer.BadParameter(str(e)) from None
    console = _show(results, as_json)
    if console is None:
        return
    raised = sum(r.end_reason == "error" for r in results.episodes)
    kept = results.meta.get("resumed", 0)
    console.print(f"wall time {results.wall_s:.1f} s; tables, CSV and JSON in [bold]{out_dir}[/]"
                  + (f"; {kept} episodes were in the store already" if kept else "")
                  + (f"; [red]{raised} episodes raised[/] (tracebacks in "
                     f"{out_dir / 'errors.log'})" if raised else ""), highlight=False)


def merge_cmd(
    folders: Annotated[list[Path], typer.Argument(
        help="output folders of `clue bench tasks` (their results stores) to join")],
    out: Annotated[Path, typer.Option(
        help="the folder of the joined store, its logs, tables and index.html")],
    as_json: Annotated[bool, typer.Option(
        "--json", help="print only the aggregate JSON object")] = False,
) -> None:
    """Join the results stores of several runs or machines into one set of tables."""
    from clue.bench.merge import MergeError, merge_stores
    from clue.outputs import check_output_dir

    check_output_dir(out, "--out")
    try:
        results = merge_stores(folders, out)
    except (MergeError, StoreError) as e:
        raise typer.BadParameter(str(e)) from None
    console = _show(results, as_json)
    if console is None:
        return
    m = results.meta
    console.print(f"{len(results.episodes)} episodes from {len(folders)} stores"
                  + (f"; {m['duplicates']} found twice, kept once" if m["duplicates"] else "")
                  + (f" ([yellow]{m['conflicts']} of them differ[/]: the first folder's "
                     "row is kept)" if m["conflicts"] else "")
                  + f"; tables, CSV and JSON in [bold]{out}[/]", highlight=False)


def paths_cmd(
    trials: Annotated[int, typer.Option(min=1, help="instances per number of waypoints")] = 25,
    min_points: Annotated[int, typer.Option(min=1, help="fewest waypoints")] = 2,
    max_points: Annotated[int, typer.Option(min=1, max=EXACT_LIMIT,
                                            help="most waypoints")] = 10,
    seed: Annotated[int | None, typer.Option(
        min=0, help="seed of the sampled instances (config seed; default 0)")] = None,
    llm: Annotated[str | None, typer.Option(
        help="also run path_llm, clue_hint, clue_no_hint with this LLM: openai:MODEL | "
             "URL#MODEL | openai:MODEL@URL | scripted:PATH | manual | record:SPEC:FILE | "
             "replay:FILE (config llm.spec; rule: offline methods only)")] = None,
    temperature: Annotated[float | None, typer.Option(
        help="LLM sampling temperature (config llm.temperature; server default if "
             "unset)")] = None,
    out: Annotated[Path | None, typer.Option(
        help="directory for paths.json, paths.png and index.html")] = None,
    engine: Annotated[str | None, typer.Option(
        help="pool: the trials in this process, in order; ray: as Ray tasks, locally or "
             "on a cluster, not with record:/replay: (config bench.engine; default pool)"
    )] = None,
    address: RayAddress = None,
    workers: Annotated[int | None, typer.Option(
        min=1, help="with --engine ray and no --address, the local Ray's CPUs (config "
                    "bench.workers; default: min(4, CPUs))")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print the JSON object")] = False,
    config_file: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """§5.4: path length of TSP, heuristics and LLM orders relative to the optimal tour."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from clue.config.build import make_llm
    from clue.llm.record import is_recorded
    from clue.outputs import check_output_dir

    cfg = resolve(config_file, sets, {"seed": seed, "llm.spec": llm,
                                      "llm.temperature": temperature, "bench.engine": engine,
                                      "bench.address": address, "bench.workers": workers})
    spec = None if cfg.llm.spec == "rule" else cfg.llm.spec
    spread = None  # the trials in this process, in order
    if cfg.bench.engine == "ray":
        if spec is not None and is_recorded(spec):
            raise typer.BadParameter("record:/replay: keep one file of calls in order, and "
                                     "Ray runs the trials at once: record or replay without "
                                     "--engine ray", param_hint="--llm")
        from clue.bench.ray_engine import ray_trials

        ray_engine = _ray_engine(cfg, cfg.bench.workers or default_workers())
        try:
            ray_engine.require()
        except SweepError as e:
            raise typer.BadParameter(str(e), param_hint="--engine") from None
        spread = ray_trials(ray_engine, cfg)
    elif cfg.bench.address is not None:
        raise typer.BadParameter("joins a Ray cluster: give --engine ray too",
                                 param_hint="--address")
    console = Console(stderr=as_json)
    if out is not None:
        check_output_dir(out, "--out")  # before the trials, not after
    try:
        config = PathsConfig(trials, min_points, max_points, cfg.seed, spec)
        model = make_llm(cfg) if spec is not None else None
    except (ValueError, SpecError, LLMError) as e:
        raise typer.BadParameter(str(e)) from None
    try:
        if as_json:
            result = run_paths(config, model, trials=spread)
        else:
            total = len(config.sizes) * config.trials
            with Progress(TextColumn("[bold]paths[/] {task.description}"), BarColumn(),
                          MofNCompleteColumn(), console=console, transient=True) as bar:
                task = bar.add_task("", total=total)

                def tick(n: int, trial: int) -> None:
                    bar.update(task, advance=1, description=f"{n} waypoints")

                result = run_paths(config, model, tick, spread)
    except SweepError as e:
        raise typer.BadParameter(str(e), param_hint="--engine") from None
    except LLMError as e:
        console.print(f"[red]LLM failed:[/] {e}")
        raise typer.Exit(1) from None
    if out is not None:
        from clue.bench.pages import paths_index

        js, png = write_outputs(result, out)
        index = paths_index(result, out)
        if not as_json:
            console.print(f"-> [bold]{js}[/], [bold]{png}[/], [bold]{index}[/]")
    if as_json:
        print(json.dumps(result))
        return
    console.print(summary_table(result))
    if model is None:
        console.print("[dim]offline methods only; pass --llm SPEC for path_llm, clue_hint "
                      "and clue_no_hint[/]")
    else:
        u = result["llm_usage"]
        calls = sum(v["calls"] for v in u.values())
        tokens = sum(v["total_tokens"] for v in u.values())
        est = any(v["tokens_estimated"] for v in u.values())
        console.print(f"LLM {getattr(model, 'name', spec)}: {calls} calls, {tokens} tokens"
                      + (" (estimated: counted locally)" if est else ""))
    console.print(f"[dim]{result['config']['wall_s']:.1f} s[/]")
