"""The ``clue`` command line."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console
from rich.table import Table

from clue.world.scene import SceneError, builtin_scene_names, resolve_scene

if TYPE_CHECKING:
    from clue.episode import StepRecord
    from clue.run import EpisodeRun
    from clue.viz.base import EpisodeView

app = typer.Typer(no_args_is_help=True, add_completion=False,
                  help="CLUE: closed-loop contextual uncertainty resolution.")
world_app = typer.Typer(no_args_is_help=True, help="Inspect the simulated environments.")
bench_app = typer.Typer(no_args_is_help=True, help="Benchmarks that print numbers.")
app.add_typer(world_app, name="world")
app.add_typer(bench_app, name="bench")
console = Console()


def _parse_pose(text: str) -> tuple[float, float, float]:
    try:
        parts = [float(v) for v in text.split(",")]
    except ValueError:
        raise typer.BadParameter("expected X,Y or X,Y,YAW_DEG (numbers)") from None
    if len(parts) == 2:
        parts.append(0.0)
    if len(parts) != 3:
        raise typer.BadParameter("expected X,Y or X,Y,YAW_DEG")
    return parts[0], parts[1], parts[2]


@world_app.command("list")
def world_list() -> None:
    """The built-in environments."""
    t = Table("env", "description", "area (m²)", "objects", "categories")
    for name in builtin_scene_names():
        s = resolve_scene(name)
        t.add_row(name, s.description, f"{s.area_m2:.0f}", str(len(s.objects)),
                  str(len(s.categories())))
    console.print(t)


@world_app.command("show")
def world_show(env: Annotated[str, typer.Argument(help="built-in name or scene file")],
               out: Annotated[Path, typer.Option(help="PNG to write")] = Path("top.png")) -> None:
    """Top-down plan: walls, labelled objects, robot start. Also validates a scene file."""
    from clue.world.plot import save_plan

    scene = resolve_scene(env)
    save_plan(scene, out)
    console.print(f"{scene.name}: {len(scene.objects)} objects, {scene.area_m2:.0f} m² "
                  f"-> [bold]{out}[/]")


@world_app.command("view")
def world_view(env: Annotated[str, typer.Argument(help="built-in name or scene file")],
               at: Annotated[str | None, typer.Option(
                   help="camera pose X,Y,YAW_DEG (default: robot start)")] = None,
               out: Annotated[Path, typer.Option(help="PNG to write")] = Path("view.png"),
               width: int = 320, height: int = 240) -> None:
    """RGB, depth and instance images from a pose, side by side."""
    from clue.types import Pose2D
    from clue.world.plot import save_views
    from clue.world.sim import CameraConfig, SimWorld

    scene = resolve_scene(env)
    if at is None:
        s = scene.robot_start
        x, y, yaw = s.x, s.y, s.yaw_deg
    else:
        x, y, yaw = _parse_pose(at)
    with SimWorld(scene, CameraConfig(width=width, height=height)) as world:
        frame = world.render(Pose2D(x, y, math.radians(yaw)))
        save_views(frame, world.truth.instance_names, out,
                   title=f"{scene.name} from ({x:.1f}, {y:.1f}) facing {yaw:.0f}°")
        n = world.truth.n_objects
        ids = set(frame.instance.ravel().tolist()) if frame.instance is not None else set()
        seen = sorted(world.truth.instance_names[i] for i in ids if 2 <= i < 2 + n)
    console.print(f"visible: {', '.join(seen) or 'no objects'} -> [bold]{out}[/]")


@bench_app.command("perf")
def bench_perf(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Performance figures of this machine: rendering, planning, mapping."""
    from clue.bench.perf import perf_sections

    result: dict[str, float | bool] = {}
    for section in perf_sections():
        result.update(section())
    if as_json:
        print(json.dumps(result))
    else:
        t = Table("figure", "value")
        for k, v in result.items():
            t.add_row(k, str(v))
        console.print(t)


@bench_app.command("map")
def bench_map(
    env: Annotated[str, typer.Option(help="comma-separated environments")] = "lab,office,outdoor",
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Map quality: precision and recall of every category's candidates after a survey."""
    from clue.bench.map_quality import evaluate_map

    results = {e: evaluate_map(e) for e in env.split(",") if e}
    if as_json:
        print(json.dumps(results))
        return
    t = Table("env", "voxels", "precision", "recall", "recall (uncovered)",
              "most frequent false positives (queried->found)")
    for e, r in results.items():
        fps = ", ".join(f"{k} ×{v}" for k, v in list(r["false_positives_by_category"].items())[:4])
        t.add_row(e, str(r["voxels"]), str(r["precision"]), str(r["recall"]),
                  str(r["recall_visible"]), fps)
    console.print(t)


@bench_app.command("grounding")
def bench_grounding(
    env: Annotated[list[str] | None, typer.Option(
        help="a built-in environment or a scene file; repeat for several "
             "(default: lab, office, outdoor)")] = None,
    seed: Annotated[int, typer.Option(help="encoder noise seed")] = 0,
    out: Annotated[Path | None, typer.Option(
        help="directory for grounding.json and index.html (a figure per environment)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Do candidates stand for objects? Recall, purity, twins, viewpoints, focus, per scene."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from clue.bench.grounding import evaluate_grounding

    envs = env or ["lab", "office", "outdoor"]
    results: dict[str, dict[str, Any]] = {}
    names: dict[str, str] = {}
    with Progress(TextColumn("[bold]grounding[/] {task.description}"), BarColumn(),
                  MofNCompleteColumn(), console=Console(stderr=True), transient=True,
                  disable=as_json) as bar:
        job = bar.add_task("", total=len(envs))
        for e in envs:
            bar.update(job, description=e)
            r = evaluate_grounding(e, seed=seed)
            results[str(r["scene"])] = r
            names[str(r["scene"])] = e
            bar.advance(job)
    if out is not None:
        from clue.viz.bench_pages import grounding_index

        out.mkdir(parents=True, exist_ok=True)
        (out / "grounding.json").write_text(json.dumps(results, indent=2) + "\n",
                                            encoding="utf-8")
        index = grounding_index(results, names, out)
        if not as_json:
            console.print(f"-> [bold]{out / 'grounding.json'}[/], [bold]{index}[/]")
    if as_json:
        print(json.dumps(results))
        return
    keys = ("recall", "recall_near", "recall_small", "purity", "twins", "viewpoint_ok",
            "focus_ok")
    t = Table("scene", *keys, "missed", title="grounding (goals: recall >= 0.9, recall_near "
              ">= 0.95, purity >= 0.8, twins <= 1.1, viewpoint_ok = 1, focus_ok >= 0.95)")
    for name, r in results.items():
        t.add_row(name, *(str(r[k]) for k in keys), ", ".join(map(str, r["missed"]))[:60])
    console.print(t)


def _trace(rec: StepRecord) -> None:
    """One step of the live trace: hypothesis, action, what came of it."""
    from rich.markup import escape

    from clue.policy.hypothesis import Hypothesis

    hyp = Hypothesis.model_validate(rec.hypothesis).summary() if rec.hypothesis else "-"
    console.print(f"[bold cyan]step {rec.step}[/]  [dim]{escape(hyp)}[/]", highlight=False)
    console.print(f"  [bold]{escape(rec.action)}[/]", highlight=False)
    result = rec.result if len(rec.result) < 600 else rec.result[:600] + " …"
    tag = "[red]REJECTED:[/]" if rec.rejected else "[green]→[/]"
    console.print(f"  {tag} {escape(result)}", highlight=False)
    for note in rec.notes:
        if note.startswith("re-asked"):
            console.print(f"  [yellow]{escape(note)}[/]", highlight=False)


def _report(run: EpisodeRun) -> None:
    r = run.result
    t = Table(title="episode", show_header=False)
    t.add_row("answer", r.answer_text or f"(none: {r.end_reason})")
    t.add_row("answer refers to", (", ".join(r.answer_nodes) or "-")
              + " (the robot's node names; the grader below uses the scene's)")
    if run.grade is not None:
        ok = "[green]success[/]" if run.grade.success else "[red]failure[/]"
        t.add_row("graded", f"{ok} — {run.grade.reason}")
    else:
        t.add_row("graded", "n/a (free-form task: use --task ID for one with a success condition)")
    est = " (estimated: counted locally)"
    t.add_row("actions", f"{r.actions} ({r.end_reason})")
    t.add_row("time", f"{r.time_s:.1f} s simulated behaviours + model latency "
              f"(wall {r.wall_time_s:.1f} s)")
    t.add_row("LLM calls / tokens", f"{r.llm_calls} / {r.llm_tokens}"
              + (est if r.llm_tokens_estimated else ""))
    t.add_row("VLM calls / tokens", f"{r.vlm_calls} / {r.vlm_tokens}"
              + (est if r.vlm_tokens_estimated else ""))
    if r.error:
        t.add_row("error", r.error)
    if run.log_path:
        t.add_row("log", str(run.log_path))
    console.print(t)


@app.command("run")
def run_cmd(
    instruction: Annotated[str | None, typer.Argument(help="the task, in natural language")] = None,
    env: Annotated[str, typer.Option(help="built-in environment or scene file")] = "lab",
    task: Annotated[str | None, typer.Option(help="a benchmark task id or task file instead "
                                                  "of INSTRUCTION (graded)")] = None,
    llm: Annotated[str, typer.Option(help="rule (offline) | openai:MODEL | URL#MODEL | "
                                          "openai:MODEL@URL | manual | scripted:PATH")] = "rule",
    vlm: Annotated[str, typer.Option(help="sim | openai:MODEL | URL#MODEL")] = "sim",
    budget: Annotated[int, typer.Option(min=1, help="action budget N")] = 20,
    log: Annotated[Path, typer.Option(help="directory for the JSONL episode log")] = Path("runs"),
    png: Annotated[Path | None, typer.Option(help="top-down picture of the episode")] = None,
    rerun: Annotated[Path | None, typer.Option(
        "--rerun", help="write a Rerun recording (.rrd) of the episode (needs the rerun "
                        "extra)")
    ] = None,
    rerun_spawn: Annotated[bool, typer.Option(
        "--rerun-spawn", help="stream the episode to a Rerun viewer it starts")] = False,
    report: Annotated[Path | None, typer.Option(
        help="write the episode's HTML report to this file")] = None,
    quiet: Annotated[bool, typer.Option(
        "--quiet", "-q", help="no live trace: only the summary at the end")] = False,
) -> None:
    """Hand the robot a task and watch it resolve it, step by step."""
    from clue.bench.tasks import load_tasks
    from clue.run import run_episode

    t = None
    if task is not None:
        t = load_tasks([task])[0]
        instruction = t.instruction
    if not instruction:
        raise typer.BadParameter("give INSTRUCTION or --task")
    log_path = _log_path(log, t.id if t else "run")
    if llm == "rule":
        console.print("[yellow]policy: offline rule-based policy (no LLM); pass --llm to use "
                      "a model[/]")
    console.print(f"[bold]task:[/] {instruction}  [dim]({t.env if t else env})[/]")
    view = _rerun_view(rerun, rerun_spawn)
    run = run_episode(instruction, env, llm=llm, vlm=vlm, budget=budget, task=t,
                      log_path=log_path, on_step=None if quiet else _trace, view=view)
    _report(run)
    if png is not None:
        from clue.episode_plot import save_episode_plot

        save_episode_plot(run, png)
        console.print(f"picture -> [bold]{png}[/]")
    if rerun is not None:
        console.print(f"recording -> [bold]{rerun}[/] (open it with: rerun {rerun})")
    if report is not None:
        from clue.viz.report import write_report

        console.print(f"report -> [bold]{write_report(log_path, report)}[/]")


def _rerun_view(path: Path | None, spawn: bool) -> EpisodeView | None:
    if path is None and not spawn:
        return None
    from clue.viz.base import rerun_episode_view

    return rerun_episode_view(path, spawn=spawn)


@app.command("demo")
def demo_cmd(out: Annotated[Path, typer.Option(help="directory for the log and picture")] =
             Path("demo"),
             quiet: Annotated[bool, typer.Option("--quiet", "-q", help="no live trace")] =
             False) -> None:
    """Offline demo: "locate the barrel with the hazardous content" in the lab.

    Writes the log, the top-down picture, the HTML report and, where the optional Rerun
    SDK is installed, a recording."""
    import shutil

    from clue.bench.tasks import load_tasks
    from clue.episode_log import asset_dir
    from clue.run import run_episode
    from clue.viz.base import ViewerError
    from clue.viz.report import write_report

    t = load_tasks(["lab_hazardous_barrel"])[0]
    out.mkdir(parents=True, exist_ok=True)
    log_path = out / "episode.jsonl"
    log_path.unlink(missing_ok=True)  # logs append: a second demo must not mix two episodes
    console.print("[yellow]offline demo: rule-based policy and simulated VLM, no API key "
                  "needed[/]")
    console.print(f"[bold]task:[/] {t.instruction}  [dim]({t.env})[/]")
    try:
        view = _rerun_view(out / "episode.rrd", spawn=False)
    except ViewerError as e:  # the demo still runs without the optional viewer
        console.print(f"[yellow]no recording: {e}[/]")
        view = None
    run = run_episode(t.instruction, t.env, task=t, log_path=log_path,
                      on_step=None if quiet else _trace, view=view)
    _report(run)
    shutil.copyfile(asset_dir(log_path) / "topdown.png", out / "episode.png")
    console.print(f"picture -> [bold]{out / 'episode.png'}[/]")
    console.print(f"report -> [bold]{write_report(log_path, out / 'report.html')}[/]")
    if view is not None:
        console.print(f"recording -> [bold]{out / 'episode.rrd'}[/]")
    if run.grade is None or not run.grade.success:
        raise typer.Exit(1)


@app.command("report")
def report_cmd(
    logs: Annotated[list[Path], typer.Argument(help="episode logs (JSONL), e.g. from clue run")],
    out: Annotated[Path, typer.Option(help="directory for the HTML pages")] = Path("reports"),
) -> None:
    """One self-contained HTML page per episode log.

    Task, outcome, metrics, top-down picture, step timeline with camera images, folded
    prompts and replies: all from the log and the pictures beside it."""
    from clue.viz.report import write_report

    for log in logs:
        if not log.is_file():
            raise typer.BadParameter(f"{log}: no such file", param_hint="LOGS")
        try:
            page = write_report(log, out / f"{log.stem}.html")
        except ValueError as e:
            raise typer.BadParameter(str(e), param_hint="LOGS") from None
        console.print(f"{log} -> [bold]{page}[/]")


def _log_path(directory: Path, stem: str) -> Path:
    import time

    return directory / f"{time.strftime('%Y%m%d-%H%M%S')}-{stem}.jsonl"


def _mount_subapps() -> None:
    from clue.bench.harness import tasks_cmd
    from clue.bench.paths import paths_cmd
    from clue.mapping.cli import map_app

    app.add_typer(map_app, name="map")
    bench_app.command("tasks")(tasks_cmd)
    bench_app.command("paths")(paths_cmd)


_mount_subapps()


def main() -> None:
    """Entry point: user errors print one clear line, never a traceback."""
    from clue.bench.tasks import TaskError
    from clue.llm.base import LLMError
    from clue.llm.factory import SpecError
    from clue.mapping.language_map import MapFileError
    from clue.viz.base import ViewerError

    try:
        app()
    except (SceneError, TaskError, MapFileError, SpecError, LLMError, ViewerError) as e:
        from rich.markup import escape  # "clue[rerun]" is not markup

        Console(stderr=True).print(f"[red]error:[/] {escape(str(e))}", highlight=False)
        sys.exit(2)


if __name__ == "__main__":
    main()
