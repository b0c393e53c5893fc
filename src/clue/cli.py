"""The ``clue`` command line."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table

from clue.world.scene import SceneError, builtin_scene_names, resolve_scene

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
        seen = sorted({world.truth.instance_names[i] for i in set(frame.instance.ravel().tolist())
                       if i >= 2} if frame.instance is not None else set())
    console.print(f"visible: {', '.join(seen) or 'no objects'} -> [bold]{out}[/]")


@bench_app.command("perf")
def bench_perf(as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False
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


def _mount_optional() -> None:
    """Sub-commands whose modules may be absent in a partial install."""
    try:
        from clue.mapping.cli import map_app
    except ImportError:
        return
    app.add_typer(map_app, name="map")


_mount_optional()


def main() -> None:
    """Entry point: user errors print one clear line, never a traceback."""
    try:
        app()
    except SceneError as e:
        Console(stderr=True).print(f"[red]error:[/] {e}")
        sys.exit(2)


if __name__ == "__main__":
    main()
