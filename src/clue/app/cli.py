"""The ``clue`` command line."""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console
from rich.table import Table

from clue.app.config_cmd import ConfigFile, SetItems
from clue.app.config_cmd import resolve as resolve_config
from clue.app.map_cmd import spacing_option
from clue.world.scene import SceneError, builtin_scene_names, resolve_scene

if TYPE_CHECKING:
    from clue.app.run import EpisodeRun
    from clue.episode import StepRecord
    from clue.episode.recorder import EpisodeView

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
    if not all(math.isfinite(v) and abs(v) <= 1e4 for v in parts):
        raise typer.BadParameter("X, Y and YAW_DEG must be finite numbers up to 10000")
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
    from clue.outputs import check_image_file
    from clue.world.plot import save_plan

    check_image_file(out, "--out")
    scene = resolve_scene(env)
    save_plan(scene, out)
    console.print(f"{scene.name}: {len(scene.objects)} objects, {scene.area_m2:.0f} m² "
                  f"-> [bold]{_shown(str(out))}[/]")


@world_app.command("check")
def world_check(env: Annotated[str, typer.Argument(help="built-in name or scene file")],
                as_json: Annotated[bool, typer.Option("--json", help="print JSON")] = False,
                strict: Annotated[bool, typer.Option(
                    help="exit 1 when there is any warning")] = False) -> None:
    """What the robot can't find, tell apart or reach in a scene, object by object."""
    from clue.bench.scene_check import check_scene

    scene = resolve_scene(env)
    found = check_scene(scene)
    if as_json:
        print(json.dumps([{"level": f.level, "kind": f.kind, "objects": list(f.objects),
                           "message": f.message} for f in found], indent=2))
    else:
        t = Table("", "kind", "objects", "what it means", box=None, padding=(0, 1, 0, 0))
        for f in found:
            mark = "[yellow]warning[/]" if f.level == "warning" else "note"
            names = ", ".join(f.objects[:4]) + (" …" if len(f.objects) > 4 else "")
            t.add_row(mark, f.kind, names, f.message)
        if found:
            console.print(t)
        n_warn = sum(f.level == "warning" for f in found)
        console.print(f"{scene.name}: {len(scene.objects)} objects, {n_warn} warnings, "
                      f"{len(found) - n_warn} notes")
    if strict and any(f.level == "warning" for f in found):
        raise typer.Exit(1)


@world_app.command("view")
def world_view(env: Annotated[str, typer.Argument(help="built-in name or scene file")],
               at: Annotated[str | None, typer.Option(
                   help="camera pose X,Y,YAW_DEG (default: robot start)")] = None,
               out: Annotated[Path, typer.Option(help="PNG to write")] = Path("view.png"),
               width: Annotated[int, typer.Option(min=16, max=4096)] = 320,
               height: Annotated[int, typer.Option(min=16, max=4096)] = 240) -> None:
    """RGB, depth and instance images from a pose, side by side."""
    from clue.outputs import check_image_file
    from clue.types import Pose2D
    from clue.world.plot import save_views
    from clue.world.sim import CameraConfig, SimWorld

    check_image_file(out, "--out")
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


@world_app.command("record")
def world_record(
    env: Annotated[str, typer.Argument(help="built-in name or scene file")],
    out: Annotated[Path, typer.Option(help="TUM folder or bag to write")],
    fmt: Annotated[str | None, typer.Option(
        "--format", help="tum | rosbag2 | rosbag1 (default: rosbag1 for a .bag name, else a "
                         "TUM folder)")] = None,
    spacing: Annotated[float | None, typer.Option(
        help="survey waypoint spacing in m (as clue map build)",
        callback=spacing_option)] = None,
) -> None:
    """Record the survey that 'clue map build ENV' runs, to a TUM folder or a ROS bag.

    Every frame: RGB, depth, intrinsics, camera pose, stamps, instance masks."""
    from clue.app.record import RecordError, pick_format, record_survey

    try:
        stats = record_survey(env, out, pick_format(out, fmt), spacing=spacing)
    except RecordError as e:
        _error_line(str(e))
        raise typer.Exit(2) from None
    far = f"; {stats.too_far} depth returns beyond 13.1 m written as none" \
        if stats.too_far else ""
    console.print(f"{stats.frames} frames from {stats.reached}/{stats.waypoints} waypoints, "
                  f"{stats.duration_s:.1f} s, {stats.format}{far} -> [bold]{_shown(str(out))}[/]")


@bench_app.command("perf")
def bench_perf(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Performance figures of this machine: rendering, planning, mapping."""
    from clue.app.sim_cmd import rosbridge_perf_apart
    from clue.bench.perf import perf_sections

    result: dict[str, float | bool] = {}
    for section in [*perf_sections(), rosbridge_perf_apart]:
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
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """Map quality: precision and recall of every category's candidates after a survey."""
    from clue.bench.map_quality import evaluate_map

    cfg = resolve_config(config, sets)
    results = {e: evaluate_map(e, config=cfg) for e in env.split(",") if e}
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


@bench_app.command("scale")
def bench_scale(
    env: Annotated[str, typer.Option(help="a built-in environment or a scene file")] = "outdoor",
    spacing: Annotated[float | None, typer.Option(
        help="survey waypoint spacing in m (default: ~12 waypoints, >= 3 m)")] = None,
    seed: Annotated[int | None, typer.Option(
        min=0, help="encoder noise seed (config seed; default 0)")] = None,
    kind: Annotated[list[str] | None, typer.Option(
        help="exact or compressed; repeat for both (default: both)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """One scene's map built exact and compressed: voxels, bytes, file, build and load
    time and memory, ground() time, grounding figures (each phase in its own process)."""
    from clue.bench.scale import KINDS, run_scale, summary_rows

    cfg = resolve_config(config, sets, {"seed": seed})
    kinds = tuple(dict.fromkeys(kind or KINDS))
    for k in kinds:
        if k not in KINDS:
            raise typer.BadParameter(f"{k!r} is neither {' nor '.join(KINDS)}",
                                     param_hint="--kind")
    if spacing is not None and not (math.isfinite(spacing) and spacing > 0):
        raise typer.BadParameter("must be a positive number of metres", param_hint="--spacing")
    try:
        resolve_scene(env)  # a bad scene file fails here, not in a child process
    except SceneError as e:
        raise typer.BadParameter(str(e), param_hint="--env") from None
    err = Console(stderr=True)

    def said(what: str) -> None:
        if not as_json:
            err.print(f"[bold]scale[/] {env}: {what}", highlight=False)

    result = run_scale(env, cfg, spacing, kinds, progress=said)
    if as_json:
        print(json.dumps(result))
        return
    t = Table("figure", *[k for k in KINDS if k in result], title=f"{env}: the map built "
              + " and ".join(k for k in KINDS if k in result))
    for row in summary_rows(result):
        t.add_row(*row)
    console.print(t)


def _per_scene(what: str, env: list[str] | None,
               evaluate: Callable[[str], dict[str, Any]], quiet: bool
               ) -> tuple[dict[str, dict[str, Any]], dict[str, str]]:
    """``evaluate`` on each environment (default: the three built-in ones) with a
    progress bar on stderr: the figures by scene name, and each scene's ``--env``."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    envs = env or ["lab", "office", "outdoor"]
    results: dict[str, dict[str, Any]] = {}
    names: dict[str, str] = {}
    with Progress(TextColumn(f"[bold]{what}[/] {{task.description}}"), BarColumn(),
                  MofNCompleteColumn(), console=Console(stderr=True), transient=True,
                  disable=quiet) as bar:
        job = bar.add_task("", total=len(envs))
        for e in envs:
            bar.update(job, description=e)
            r = evaluate(e)
            results[str(r["scene"])] = r
            names[str(r["scene"])] = e
            bar.advance(job)
    return results, names


@bench_app.command("grounding")
def bench_grounding(
    env: Annotated[list[str] | None, typer.Option(
        help="a built-in environment or a scene file; repeat for several "
             "(default: lab, office, outdoor)")] = None,
    seed: Annotated[int | None, typer.Option(
        min=0, help="encoder noise seed (config seed; default 0)")] = None,
    out: Annotated[Path | None, typer.Option(
        help="directory for grounding.json and index.html (a figure per environment)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """Do candidates stand for objects? Recall, purity, twins, viewpoints, focus, per scene."""

    from clue.bench.grounding import evaluate_grounding
    from clue.outputs import check_output_dir, write_text_atomic

    cfg = resolve_config(config, sets, {"seed": seed})
    if out is not None:  # before the run: finding out afterwards loses it
        check_output_dir(out, "--out")
    results, names = _per_scene("grounding", env, lambda e: evaluate_grounding(e, config=cfg),
                                as_json)
    if out is not None:
        from clue.bench.pages import grounding_index

        write_text_atomic(out / "grounding.json", json.dumps(results, indent=2) + "\n")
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
    for name, r in results.items():
        if r["missed_near"]:
            look, beyond = set(r["missed_near_by_look"]), r.get("unrecognisable") or {}
            items = []
            for o in r["missed_near"]:
                why = ([f"its look scores {beyond[o]:.2f} for its category"]
                       if o in beyond else []) + (["found by its appearance"] if o in look else [])
                items.append(o + (f" ({'; '.join(why)})" if why else ""))
            console.print(f"{name}: missed near the camera: " + ", ".join(items))
            if r.get("recall_near_recognisable") is not None:
                console.print(f"{name}: recall_near over the objects their category can "
                              f"find: {r['recall_near_recognisable']}")
            console.print(f"{name}: recall_near once each candidate is inspected (what the "
                          f"VLM sees beside it counts): {r['recall_near_after_look']}")


@bench_app.command("places")
def bench_places(
    env: Annotated[list[str] | None, typer.Option(
        help="a built-in environment or a scene file with areas; repeat for several "
             "(default: lab, office, outdoor)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """Do places stand for rooms and areas, and is every frontier shown one to drive to?"""

    from clue.bench.places import evaluate_places

    cfg = resolve_config(config, sets)
    def places(e: str) -> dict[str, Any]:
        try:
            return evaluate_places(e, config=cfg)
        except ValueError as err:
            raise typer.BadParameter(str(err), param_hint="--env") from None

    results, _ = _per_scene("places", env, places, as_json)
    if as_json:
        print(json.dumps(results))
        return
    keys = ("places", "area_recall", "place_purity", "object_place_ok", "frontier_reachable",
            "frontier_span_max_m", "frontiers_hidden")
    t = Table("scene", *keys, title="places (goals: area_recall >= 0.85, object_place_ok >= "
              "0.9, frontier_reachable = 1, frontiers_hidden = 0)")
    for name, r in results.items():
        t.add_row(name, *(str(r[k]) for k in keys))
    console.print(t)


@bench_app.command("reading")
def bench_reading(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    words: Annotated[Path | None, typer.Option(
        help="a word list of your own (YAML, as clue/data/reading_words.yaml)")] = None,
    top: Annotated[int, typer.Option(min=1, max=10, help="kinds looked at per instruction")
                   ] = 3,
) -> None:
    """Task reading: how often the offline reader's first kinds hold one a person accepts.

    Goal: top-3 at least 0.8 over the shipped word list."""
    from clue.bench.reading import WordListError, evaluate_reading, load_word_list

    try:
        entries = load_word_list(words)
    except WordListError as e:
        _error_line(str(e))
        raise typer.Exit(2) from None
    result = evaluate_reading(entries, top=top)
    if as_json:
        print(json.dumps(result))
        return
    t = Table("type", "split", "instruction", f"first {top} kinds", "accepted")
    for r in result["entries"]:
        t.add_row(r["type"], r["split"], _shown(r["instruction"], 80), ", ".join(r["kinds"]),
                  "yes" if r["hit"] else "[red]no[/]")
    console.print(t)
    console.print({k: v for k, v in result.items() if k != "entries"})


@bench_app.command("faults")
def bench_faults(
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    kills: Annotated[int, typer.Option(min=0, max=50, help="SIGKILLed runs")] = 3,
    quick: Annotated[bool, typer.Option(help="skip the slow cases (a 30 s Retry-After)")
                     ] = False,
    out: Annotated[Path | None, typer.Option(
        help="folder for the generated corpus and the runs' outputs (default: a temporary "
             "one, removed afterwards)")] = None,
    only: Annotated[str | None, typer.Option(help="only the cases whose name starts so, "
                                                  "e.g. llm: or map:")] = None,
) -> None:
    """Faults from outside: a misbehaving LLM server, bad files, bad arguments, kills.

    Goals: traceback 0, hang 0, lost_steps 0, secret_leaks 0, max_s under 60."""
    import tempfile

    from clue.app.faults import run_faults

    if out is None:
        with tempfile.TemporaryDirectory(prefix="clue-faults-") as tmp:
            report = run_faults(Path(tmp), main, kills=kills, slow=not quick, only=only)
    else:
        from clue.outputs import check_output_dir

        report = run_faults(check_output_dir(out, "--out"), main, kills=kills,
                            slow=not quick, only=only)
    summary = report.summary()
    if as_json:
        print(json.dumps(summary))
    else:
        t = Table("case", "seconds", "clean", "why")
        for o in report.outcomes:
            t.add_row(o.name, f"{o.seconds:.1f}", "yes" if o.clean else "[red]no[/]",
                      _shown(o.why, 200))
        console.print(t)
        console.print({k: v for k, v in summary.items() if k != "unclean"})
    if summary["clean"] != summary["tried"]:
        raise typer.Exit(1)


def _trace(rec: StepRecord) -> None:
    """One step of the live trace: hypothesis, action, what came of it. Model and
    server text is scrubbed and its control characters made visible (:func:`_text`)."""
    from clue.policy.hypothesis import Hypothesis

    hyp = Hypothesis.model_validate(rec.hypothesis).summary() if rec.hypothesis else "-"
    console.print(f"[bold cyan]step {rec.step}[/]  [dim]{_text(hyp)}[/]", highlight=False)
    console.print(f"  [bold]{_text(rec.action)}[/]", highlight=False)
    result = rec.result if len(rec.result) < 600 else rec.result[:600] + " …"
    tag = "[red]REJECTED:[/]" if rec.rejected else "[green]→[/]"
    console.print(f"  {tag} {_text(result)}", highlight=False)
    for note in rec.notes:
        if note.startswith("re-asked"):
            console.print(f"  [yellow]{_text(note)}[/]", highlight=False)


def _referents(run: EpisodeRun) -> str:
    """The answer's nodes, each with the scene object the grader took it for where
    their names differ (the robot's drum_4 may be the scene's drum_3)."""
    nodes = run.result.answer_nodes
    if not nodes:
        return "-"
    got = run.grade.resolved if run.grade is not None else []
    if len(got) != len(nodes):
        return _shown(", ".join(nodes)) + " (the robot's node names; the grader uses the scene's)"
    region = list(run.result.answer_regions) + [False] * len(nodes)
    return _shown(", ".join(
        n if g == n else f"{n} (a region: where, not what)" if region[i]
        else f"{n} (no scene object there)" if g is None
        else f"{n} (the scene's {g})" for i, (n, g) in enumerate(zip(nodes, got, strict=True))))


def _report(run: EpisodeRun) -> None:
    """The result table. Cells are rich markup: text the LLM wrote (an answer holding
    "[/x]" would raise MarkupError) or a server said is escaped and cut."""
    r = run.result
    t = Table(title="episode", show_header=False)
    t.add_row("answer", _shown(r.answer_text, 600) or f"(none: {_shown(r.end_reason)})")
    t.add_row("answer refers to", _referents(run))
    if run.grade is not None:
        ok = "[green]success[/]" if run.grade.success else "[red]failure[/]"
        t.add_row("graded", f"{ok} — {_shown(run.grade.reason)}")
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
        t.add_row("error", _shown(r.error, 600))
    if run.log_path:
        t.add_row("log", _shown(str(run.log_path)))
    console.print(t)


MAX_INSTRUCTION_CHARS = 2000  # a task is a sentence or a paragraph, never a document
SHOWN_CHARS = 300  # of user text echoed on the terminal (rich wraps long text slowly)


def _text(text: str) -> str:
    """Text from outside for the terminal: secrets scrubbed in any encoding, control
    characters (ESC...) written visibly, rich markup escaped; line breaks kept."""
    from rich.markup import escape

    from clue.redact import shown

    return escape(shown(text, keep="\n\t"))


def _shown(text: str, limit: int = SHOWN_CHARS) -> str:
    """User or model text for a terminal line: one line, cut, secrets scrubbed, control
    characters visible, rich markup escaped."""
    from rich.markup import escape

    from clue.redact import shown

    flat = " ".join(shown(text).split())
    return escape(flat if len(flat) <= limit else flat[: limit - 1] + "…")


def _instruction(instruction: str | None, task: str | None) -> str | None:
    """The positional INSTRUCTION, checked; None when ``--task`` gives it."""
    if task is not None and instruction is not None:
        raise typer.BadParameter("give INSTRUCTION or --task, not both (a task file or id "
                                 "brings its own instruction)", param_hint="INSTRUCTION")
    if task is not None:
        return None
    if instruction is None or not instruction.strip():
        raise typer.BadParameter("give INSTRUCTION (a non-empty task in words) or --task",
                                 param_hint="INSTRUCTION")
    if len(instruction) > MAX_INSTRUCTION_CHARS:
        raise typer.BadParameter(f"is {len(instruction)} characters; at most "
                                 f"{MAX_INSTRUCTION_CHARS}", param_hint="INSTRUCTION")
    return instruction.strip()


@app.command("run")
def run_cmd(
    instruction: Annotated[str | None, typer.Argument(help="the task, in natural language")] = None,
    env: Annotated[str, typer.Option(help="built-in environment or scene file")] = "lab",
    task: Annotated[str | None, typer.Option(help="a benchmark task id or task file instead "
                                                  "of INSTRUCTION (graded)")] = None,
    llm: Annotated[str | None, typer.Option(
        help="rule (offline) | openai:MODEL | URL#MODEL | openai:MODEL@URL | manual | "
             "scripted:PATH | record:SPEC:FILE.jsonl (FILE after the last colon) | "
             "replay:FILE.jsonl | replay:strict:FILE.jsonl (config llm.spec; default rule)")
    ] = None,
    vlm: Annotated[str | None, typer.Option(
        help="sim | openai:MODEL | URL#MODEL | record:SPEC:FILE.jsonl | replay:FILE.jsonl "
             "(config vlm.spec; default sim)")] = None,
    budget: Annotated[int | None, typer.Option(
        min=1, max=1000, help="action budget N (config episode.budget; default 20)")] = None,
    seed: Annotated[int | None, typer.Option(
        min=0, help="start jitter and encoder noise; 0: the task as written (config "
                    "seed)")] = None,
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
    timeout: Annotated[float | None, typer.Option(
        min=0.1, max=3600, help="seconds to wait for one LLM/VLM server reply (config "
                                "llm.timeout_s and vlm.timeout_s; default 120)")] = None,
    tries: Annotated[int | None, typer.Option(
        min=1, max=20, help="tries per LLM/VLM call (timeouts, 429, 5xx are retried; config "
                            "llm.max_tries and vlm.max_tries; default 4)")] = None,
    prior: Annotated[Path | None, typer.Option(
        "--map", help="start from this map (clue map build, with the config's encoder: "
                      "simulated by default) instead of an empty one")] = None,
    robot: Annotated[str | None, typer.Option(
        help="drive the robot at rosbridge://HOST:PORT (a ROS robot with Nav2, or clue sim "
             "serve) instead of the in-process simulator (config robot.kind, robot.url)")
    ] = None,
    clip: Annotated[Path | None, typer.Option(
        help="encode with the transformers CLIP model in this local folder instead of the "
             "simulated encoder (config encoder.name=clip, encoder.path)")] = None,
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """Hand the robot a task and watch it resolve it, step by step."""
    from clue.app.run import run_episode
    from clue.bench.tasks import load_tasks
    from clue.episode.recorder import EpisodeInterrupted
    from clue.outputs import check_image_file, check_output_dir, check_output_file

    cfg = resolve_config(config, sets, {
        "llm.spec": llm, "vlm.spec": vlm, "episode.budget": budget, "seed": seed,
        "llm.timeout_s": timeout, "vlm.timeout_s": timeout, "llm.max_tries": tries,
        "vlm.max_tries": tries, "robot.kind": "rosbridge" if robot else None,
        "robot.url": robot, "encoder.name": "clip" if clip else None,
        "encoder.path": str(clip) if clip else None})
    given = _instruction(instruction, task)
    t = load_tasks([task])[0] if task is not None else None
    text = t.instruction if t is not None else given
    assert text is not None
    # Outputs are checked before the episode runs: finding out afterwards loses it.
    log_path = _log_path(check_output_dir(log, "--log"), t.id if t else "run")
    if png is not None:
        check_image_file(png, "--png")
    if report is not None:
        check_output_file(report, "--report", {".html", ".htm"})
    if rerun is not None:
        check_output_file(rerun, "--rerun", {".rrd"})
    if cfg.llm.spec == "rule":
        console.print("[yellow]policy: offline rule-based policy (no LLM); pass --llm to use "
                      "a model[/]")
    console.print(f"[bold]task:[/] {_shown(text)}  [dim]({_shown(t.env if t else env, 80)})[/]")
    view = _rerun_view(rerun, rerun_spawn)
    stopped = False
    try:
        if cfg.robot.kind == "rosbridge":
            from clue.app.robot_run import robot_episode, robot_needs
            from clue.robot.base import RobotError

            needs = robot_needs(cfg, t)
            scene = t.scene() if t is not None else resolve_scene(env) if needs.services \
                else None
            console.print(f"[bold]robot:[/] {_shown(str(cfg.robot.url), 200)}")
            try:
                run = robot_episode(text, scene, config=cfg, task=t, log_path=log_path,
                                    on_step=None if quiet else _trace, view=view,
                                    prior_map=prior,
                                    operator=_operator if cfg.robot.operator else None)
            except RobotError as e:
                _error_line(str(e))
                raise typer.Exit(2) from None
        else:
            run = run_episode(text, env, config=cfg, task=t, log_path=log_path,
                              on_step=None if quiet else _trace, view=view, prior_map=prior)
    except EpisodeInterrupted as stop:
        if stop.run is None:  # pragma: no cover (the runner always sets it)
            raise
        run, stopped = stop.run, True  # the outputs below are written all the same
    _report(run)
    if png is not None:
        from clue.viz.episode_plot import save_episode_plot

        save_episode_plot(run.result, run.scene, run.grid, run.outcome, png)
        console.print(f"picture -> [bold]{_shown(str(png))}[/]")
    if rerun is not None:
        console.print(f"recording -> [bold]{_shown(str(rerun))}[/] "
                      f"(open it with: rerun {_shown(str(rerun))})")
    if report is not None:
        from clue.viz.report import write_report

        console.print(f"report -> [bold]{_shown(str(write_report(log_path, report)))}[/]")
    if stopped:
        made = [what for what, path in (("picture", png), ("report", report),
                                         ("recording", rerun)) if path is not None]
        _error_line(f"interrupted (Ctrl-C) after {len(run.result.steps)} recorded step(s); "
                    f"the log {log_path} ends with its end record"
                    + (f"; {', '.join(made)} written" if made else ""))
        raise typer.Exit(130)
    if run.result.end_reason in ("llm error", "vlm error", "robot error"):
        _error_line(run.result.error or run.result.end_reason)
        raise typer.Exit(1)


def _operator(request: str) -> tuple[bool, str]:
    """``robot.operator``: a person at the terminal grasps or places for the robot."""
    console.print(f"[bold yellow]operator:[/] {_shown(request, 400)}")
    try:
        ok = typer.confirm("done?", default=True)
        said = typer.prompt("what happened (enter: nothing to add)", default="",
                            show_default=False)
    except (EOFError, typer.Abort):
        return False, "no operator answered (the terminal closed)"
    return ok, " ".join(said.split())[:300]


def _rerun_view(path: Path | None, spawn: bool) -> EpisodeView | None:
    if path is None and not spawn:
        return None
    from clue.viz.viewer import rerun_episode_view

    return rerun_episode_view(path, spawn=spawn)


@app.command("demo")
def demo_cmd(out: Annotated[Path, typer.Option(help="directory for the log and picture")] =
             Path("demo"),
             quiet: Annotated[bool, typer.Option("--quiet", "-q", help="no live trace")] =
             False,
             config: ConfigFile = None,
             sets: SetItems = None) -> None:
    """Offline demo: "locate the barrel with the hazardous content" in the lab.

    Writes the log, the top-down picture, the HTML report and, where the optional Rerun
    SDK is installed, a recording."""
    import shutil

    from clue.app.run import run_episode
    from clue.bench.tasks import load_tasks
    from clue.episode.log import asset_dir
    from clue.outputs import check_output_dir
    from clue.viz.report import write_report
    from clue.viz.viewer import ViewerError

    cfg = resolve_config(config, sets)
    t = load_tasks(["lab_hazardous_barrel"])[0]
    check_output_dir(out, "--out")
    log_path = out / "episode.jsonl"
    log_path.unlink(missing_ok=True)  # the demo's log is replaced on purpose, run by run
    if (cfg.llm.spec, cfg.vlm.spec) == ("rule", "sim"):
        console.print("[yellow]offline demo: rule-based policy and simulated VLM, no API key "
                      "needed[/]")
    else:
        console.print(f"demo with llm={_shown(cfg.llm.spec, 80)}, vlm={_shown(cfg.vlm.spec, 80)}")
    console.print(f"[bold]task:[/] {t.instruction}  [dim]({t.env})[/]")
    try:
        view = _rerun_view(out / "episode.rrd", spawn=False)
    except ViewerError as e:  # the demo still runs without the optional viewer
        console.print(f"[yellow]no recording: {e}[/]")
        view = None
    run = run_episode(t.instruction, t.env, config=cfg, task=t, log_path=log_path,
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
    prompts and replies: all from the log and the pictures beside it. A log is read as
    untrusted input: what does not fit its schema is left out, one warning line each."""
    from clue.files import InputFileError
    from clue.outputs import check_output_dir, unique_path, write_text_atomic
    from clue.viz.report import EpisodeLogData, render_report

    check_output_dir(out, "--out")
    taken: set[Path] = set()  # two logs named episode.jsonl get two pages
    for log in logs:
        try:
            data = EpisodeLogData.read(log)
            html = render_report(data)
        except (InputFileError, ValueError) as e:
            raise typer.BadParameter(_shown(str(e), MAX_ERROR_CHARS), param_hint="LOGS"
                                     ) from None
        page = write_text_atomic(unique_path(out / f"{log.stem}.html", taken), html)
        for problem in data.problems:
            Console(stderr=True).print(f"[yellow]warning:[/] {_shown(problem, 400)}",
                                       highlight=False, soft_wrap=True)
        console.print(f"{_shown(str(log))} -> [bold]{_shown(str(page))}[/]")


def _log_path(directory: Path, stem: str) -> Path:
    """A log name no other run can pick: the time to the second (so logs sort), the
    process id and random bits (so two runs in one second differ). The log is then
    created exclusively, so even a collision could not mix two episodes."""
    import os
    import secrets
    import time

    return directory / (f"{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}-"
                        f"{secrets.token_hex(4)}-{stem}.jsonl")


MAX_ERROR_CHARS = 2000


def _error_line(message: str) -> None:
    """One error line on stderr, markup-safe (brackets in the message stay), secrets
    scrubbed and control characters visible (a server's words may be in it)."""
    from rich.markup import escape

    from clue.redact import shown

    text = " ".join(shown(message).split())
    if len(text) > MAX_ERROR_CHARS:
        text = text[: MAX_ERROR_CHARS - 1] + "…"
    Console(stderr=True).print(f"[red]error:[/] {escape(text)}", highlight=False,
                               soft_wrap=True)


def _mount_subapps() -> None:
    from clue.app.bench_cmd import merge_cmd, paths_cmd, tasks_cmd
    from clue.app.config_cmd import config_app
    from clue.app.map_cmd import map_app
    from clue.app.sim_cmd import sim_app

    app.add_typer(map_app, name="map")
    app.add_typer(sim_app, name="sim")
    app.add_typer(config_app, name="config")
    bench_app.command("tasks")(tasks_cmd)
    bench_app.command("paths")(paths_cmd)
    bench_app.command("merge")(merge_cmd)


_mount_subapps()


def main(argv: list[str] | None = None) -> None:
    """Entry point: user errors print one clear line, never a traceback. ``argv``
    replaces ``sys.argv[1:]`` (the fault benchmark runs the CLI in-process)."""
    from clue.bench.tasks import TaskError
    from clue.config import ConfigError
    from clue.llm.base import LLMError, SpecError
    from clue.mapping.language_map import MapFileError
    from clue.outputs import OutputPathError
    from clue.redact import ScrubbingStream
    from clue.viz.viewer import ViewerError

    # Every byte the program prints goes through the scrubber: a key a server echoed
    # cannot reach the terminal whichever path printed it.
    if not isinstance(sys.stdout, ScrubbingStream):
        sys.stdout = ScrubbingStream(sys.stdout)
    if not isinstance(sys.stderr, ScrubbingStream):
        sys.stderr = ScrubbingStream(sys.stderr)
    from clue.files import InputFileError
    from clue.recordings import RecordingError

    try:
        app(args=argv, prog_name="clue")
    except (SceneError, TaskError, MapFileError, SpecError, LLMError, OutputPathError,
            ViewerError, ConfigError, InputFileError, RecordingError) as e:
        _error_line(str(e))
        sys.exit(2)
    except OSError as e:
        # The last line of defence: the system refused a file (a name too long, a full
        # disk, no permission) somewhere no check foresaw; that is the user's to fix,
        # and one line says which file and why.
        where = f"{e.filename}: " if e.filename else ""
        _error_line(f"{where}{e.strerror or type(e).__name__}")
        sys.exit(2)


if __name__ == "__main__":
    main()
