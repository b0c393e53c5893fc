"""``clue bench tasks`` and ``clue bench paths``: the benchmark harness and the §5.4 path
experiment, with their options (the other ``clue bench`` commands are in
:mod:`clue.app.cli`)."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Annotated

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
from clue.bench.tasks import Task, TaskError, builtin_tasks, load_tasks
from clue.episode.executor import EpisodeConfig
from clue.llm.base import LLMError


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


def _one_file_per_episode(spec: str, option: str) -> None:
    """A recording holds one episode's calls in order; a benchmark runs many, in parallel
    workers, so recording or replaying one is refused rather than interleaved."""
    from clue.llm.record import is_recorded

    if is_recorded(spec):
        raise typer.BadParameter(
            "record:/replay: keep one episode per file and a benchmark runs many; record "
            "the episodes one by one with `clue run --task ID " + option + " record:SPEC:FILE`",
            param_hint=option)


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


def tasks_cmd(
    methods: Annotated[str, typer.Option(help=_methods_help())] = ",".join(METHOD_NAMES),
    llm: Annotated[str | None, typer.Option(
        help="rule (offline) or an LLM spec, as for `clue run` but not record:/replay: "
             "(config llm.spec; default rule)")] = None,
    vlm: Annotated[str | None, typer.Option(
        help="sim | openai:MODEL | URL#MODEL, not record:/replay: (config vlm.spec; "
             "default sim)")] = None,
    tasks: Annotated[str | None, typer.Option(
        help="comma-separated task ids or task files (default: all built-in)")] = None,
    workers: Annotated[int | None, typer.Option(
        min=1, help="worker processes (config bench.workers; default: min(4, CPUs))")] = None,
    out: Annotated[Path, typer.Option(help="directory for logs, tables, CSV and JSON")] =
        Path("bench_out"),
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
    """Tables 1 and 2 of the paper: every method on every task, SEEDS episodes each."""
    from rich.console import Console

    from clue.app.methods import run_method
    from clue.bench.harness import run_benchmark
    from clue.bench.tables import aggregate, print_tables
    from clue.outputs import check_output_dir

    cfg = resolve(config, sets, {"llm.spec": llm, "vlm.spec": vlm, "bench.workers": workers,
                                 "episode.budget": budget, "bench.seeds": seeds})
    method_list = _parse_methods(methods)
    task_list = _parse_tasks(tasks)
    # On the effective specs: a record/replay spec may come from --config or --set too.
    _one_file_per_episode(cfg.llm.spec, "--llm")
    _one_file_per_episode(cfg.vlm.spec, "--vlm")
    check_output_dir(out, "--out")  # before hours of episodes, not after
    n_workers = cfg.bench.workers or default_workers()
    n_seeds = cfg.bench.seeds
    err = Console(stderr=True)
    if not as_json:
        err.print(f"[bold]{len(method_list)} methods × {len(task_list)} tasks × {n_seeds} "
                  f"seeds[/] = {len(method_list) * len(task_list) * n_seeds} episodes, "
                  f"budget {cfg.episode.budget}, {n_workers} workers, llm={cfg.llm.spec}, "
                  f"vlm={cfg.vlm.spec} -> {out}", highlight=False)
    results = run_benchmark(method_list, task_list, runner=run_method, config=cfg,
                            workers=n_workers, out_dir=out, progress=not as_json, console=err)
    if as_json:
        print(json.dumps(aggregate(results.episodes, results.methods), indent=2))
        return
    console = Console()
    print_tables(results, console)
    raised = sum(r.end_reason == "error" for r in results.episodes)
    console.print(f"wall time {results.wall_s:.1f} s; tables, CSV and JSON in [bold]{out}[/]"
                  + (f"; [red]{raised} episodes raised[/] (tracebacks in "
                     f"{out / 'errors.log'})" if raised else ""), highlight=False)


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
    as_json: Annotated[bool, typer.Option("--json", help="print the JSON object")] = False,
    config_file: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """§5.4: path length of TSP, heuristics and LLM orders relative to the optimal tour."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from clue.config.build import make_llm
    from clue.llm.base import SpecError
    from clue.outputs import check_output_dir

    cfg = resolve(config_file, sets, {"seed": seed, "llm.spec": llm,
                                      "llm.temperature": temperature})
    spec = None if cfg.llm.spec == "rule" else cfg.llm.spec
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
            result = run_paths(config, model)
        else:
            total = len(config.sizes) * config.trials
            with Progress(TextColumn("[bold]paths[/] {task.description}"), BarColumn(),
                          MofNCompleteColumn(), console=console, transient=True) as bar:
                task = bar.add_task("", total=total)

                def tick(n: int, trial: int) -> None:
                    bar.update(task, advance=1, description=f"{n} waypoints")

                result = run_paths(config, model, tick)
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
