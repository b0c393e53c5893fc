"""``clue map``: build a map of a simulated environment, query a saved map."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich import box
from rich.console import Console
from rich.table import Column, Table

from clue.app.config_cmd import ConfigFile, SetItems, resolve

if TYPE_CHECKING:
    from clue.types import Outcome
    from clue.viz.rerun_view import RerunRecording


def _recording(name: str, path: Path | None, spawn: bool) -> RerunRecording | None:
    if path is None and not spawn:
        return None
    from clue.viz.viewer import rerun_backend

    rec: RerunRecording = rerun_backend().RerunRecording(name, path, spawn)
    return rec


MIN_SPACING, MAX_SPACING = 0.5, 100.0  # m between survey waypoints


def spacing_option(value: float | None) -> float | None:
    """``--spacing``: finite, within bounds (0 would plan infinitely many waypoints)."""
    if value is not None and not (math.isfinite(value) and MIN_SPACING <= value <= MAX_SPACING):
        raise typer.BadParameter(f"a spacing in metres from {MIN_SPACING:g} to "
                                 f"{MAX_SPACING:g}, got {value}")
    return value


map_app = typer.Typer(no_args_is_help=True,
                      help="Build and query language-embedded maps.")
console = Console()


def _fail(message: str) -> typer.Exit:
    from rich.markup import escape

    from clue.redact import shown

    # escaped: "[xmin, ymin, xmax, ymax]" in a message is text, not rich markup; a
    # file's control characters are shown, not obeyed
    Console(stderr=True).print(f"[red]error:[/] {escape(' '.join(shown(message).split()))}",
                               highlight=False, soft_wrap=True)
    return typer.Exit(2)


@map_app.command("build")
def map_build(env: Annotated[str | None, typer.Argument(
                  help="built-in name or scene file to survey; with a recording: the "
                       "simulated scene it was recorded in (simulated encoder)")] = None,
              out: Annotated[Path, typer.Option(help="map file to write")] = Path("lab.map"),
              spacing: Annotated[float | None, typer.Option(
                  help="survey waypoint spacing in m (default: ~12 waypoints, >= 3 m)",
                  callback=spacing_option)] = None,
              seed: Annotated[int | None, typer.Option(
                  min=0, help="encoder noise seed (config seed; default 0)")] = None,
              clip: Annotated[Path | None, typer.Option(
                  help="encode with the transformers CLIP model in this local folder "
                       "(save_pretrained layout) instead of the simulated encoder (config "
                       "encoder.name=clip, encoder.path)")] = None,
              rerun: Annotated[Path | None, typer.Option(
                  "--rerun", help="write a Rerun recording (.rrd) of the survey")] = None,
              rerun_spawn: Annotated[bool, typer.Option(
                  "--rerun-spawn", help="stream the survey to a Rerun viewer")] = False,
              quiet: Annotated[bool, typer.Option("--quiet", "-q", help="no progress bar")] =
              False,
              tum: Annotated[Path | None, typer.Option(
                  help="build from a TUM RGB-D folder instead of surveying",
                  rich_help_panel="Recordings")] = None,
              rosbag: Annotated[Path | None, typer.Option(
                  help="build from a ROS 1 (.bag) or ROS 2 (folder) bag instead of surveying",
                  rich_help_panel="Recordings")] = None,
              intrinsics: Annotated[str | None, typer.Option(
                  help="fx,fy,cx,cy in px (TUM; default: camera.yaml in the folder)",
                  rich_help_panel="Recordings")] = None,
              color_topic: Annotated[str, typer.Option(
                  help="sensor_msgs/Image colour topic", rich_help_panel="Recordings")] =
              "/camera/color/image_raw",
              depth_topic: Annotated[str | None, typer.Option(
                  help="depth registered to colour, 16UC1 mm or 32FC1 m (default: "
                       "/camera/aligned_depth_to_color/image_raw, else "
                       "/camera/depth/image_raw)", rich_help_panel="Recordings")] = None,
              info_topic: Annotated[str, typer.Option(
                  help="sensor_msgs/CameraInfo topic", rich_help_panel="Recordings")] =
              "/camera/color/camera_info",
              fixed_frame: Annotated[str, typer.Option(
                  help="/tf frame that becomes the map frame (z up, floor at 0)",
                  rich_help_panel="Recordings")] = "map",
              camera_frame: Annotated[str | None, typer.Option(
                  help="the camera's optical frame (default: the colour images' frame_id)",
                  rich_help_panel="Recordings")] = None,
              odom: Annotated[str | None, typer.Option(
                  help="nav_msgs/Odometry topic for the poses instead of /tf",
                  rich_help_panel="Recordings")] = None,
              max_dt: Annotated[float, typer.Option(
                  help="seconds between a colour image and its depth image / pose at most",
                  rich_help_panel="Recordings")] = 0.02,
              config: ConfigFile = None,
              sets: SetItems = None) -> None:
    """Survey a simulated scene into a map file, or fuse a recording (--tum, --rosbag).

    The simulated robot looks around, then surveys the free space (simulated encoder,
    or a CLIP model from a local folder). Either way the map is built from the config
    (map.*, encoder.*, seed) and is the one an episode with the same config builds."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from clue.config import ConfigError
    from clue.config.build import make_encoder, make_map
    from clue.mapping.survey import survey
    from clue.outputs import OutputPathError, check_output_file
    from clue.recordings import RecordingError
    from clue.robot.sim import SimRobot
    from clue.world.scene import SceneError, resolve_scene
    from clue.world.sim import SimWorld

    recorded = tum is not None or rosbag is not None
    try:
        cfg = resolve(config, sets, {"seed": seed, "encoder.name": "clip" if clip else None,
                                     "encoder.path": str(clip) if clip else None})
        check_output_file(out, "--out")
        if rerun is not None:
            check_output_file(rerun, "--rerun", {".rrd"})
        if recorded:
            from clue.app.recording_map import BagOptions, open_recording

            recording = open_recording(tum, rosbag, max_dt, intrinsics, BagOptions(
                color_topic, depth_topic, info_topic, fixed_frame, camera_frame, odom))
        elif env is None:
            raise RecordingError("give ENV (a built-in name or scene file) to survey, or a "
                                 "recording: --tum DIR or --rosbag BAG")
        else:
            scene = resolve_scene(env)
    except (SceneError, OutputPathError, RecordingError, ConfigError) as e:
        raise _fail(str(e)) from None
    encoder = None
    if cfg.encoder.name != "sim":  # loaded before the survey: a wrong folder fails at once
        try:
            encoder = make_encoder(cfg)
        except (FileNotFoundError, ValueError, ImportError) as e:
            raise _fail(str(e)) from None
    rec = _recording("map", rerun, rerun_spawn)
    if recorded:
        from clue.app.recording_map import map_from_recording

        try:
            line = map_from_recording(env, out, recording, cfg, encoder, quiet, rec)
        except (SceneError, RecordingError) as e:
            raise _fail(str(e)) from None
        console.print(line, highlight=False)
        return
    with SimWorld(scene) as world, Progress(
            TextColumn("[bold]survey"), BarColumn(), MofNCompleteColumn(),
            TextColumn("waypoints, {task.fields[frames]} frames"),
            console=Console(stderr=True), disable=quiet, transient=True) as bar:
        robot = SimRobot(world)
        lmap = make_map(world, cfg, encoder)
        job = bar.add_task("survey", total=None, frames=0)
        n_frames = 0

        def heard(outcome: Outcome, i: int, total: int) -> None:
            nonlocal n_frames
            n_frames += len(outcome.frames)
            bar.update(job, completed=i, total=total, frames=n_frames)
            if rec is not None and outcome.frames:
                rec.set_time("frame", sequence=n_frames)
                rec.log_frame(outcome.frames[-1])
                rec.log_map(lmap)

        stats = survey(robot, lmap, world.occupancy(), spacing=spacing, on_outcome=heard)
    if rec is not None:
        rec.close()
    lmap.save(out)
    console.print(f"{scene.name}: {stats.frames} frames from {stats.reached}/{stats.waypoints} "
                  f"waypoints ({stats.distance_m:.0f} m), {len(lmap.voxels)} voxels, "
                  f"{out.stat().st_size / 1e6:.1f} MB -> [bold]{out}[/]")


@map_app.command("query")
def map_query(mapfile: Annotated[Path, typer.Argument(help="a map from 'clue map build'")],
              concept: Annotated[str, typer.Argument(help='what to look for, e.g. "barrel"')],
              png: Annotated[Path | None, typer.Option(help="top-down picture to write")] = None,
              robot: Annotated[str | None, typer.Option(
                  help="robot position X,Y (default: where the map's last frame was taken)")
              ] = None,
              rerun: Annotated[Path | None, typer.Option(
                  "--rerun", help="write a Rerun recording (.rrd): the map coloured by "
                                  "relevancy, candidates, viewpoints, tour")] = None,
              rerun_spawn: Annotated[bool, typer.Option(
                  "--rerun-spawn", help="show it in a Rerun viewer")] = False,
              config: ConfigFile = None,
              sets: SetItems = None) -> None:
    """Ground a concept: candidates, viewpoints and the suggested tour.

    With the config's grounding settings; the map keeps the rest as it was built."""
    import numpy as np
    from rich.markup import escape

    from clue.config import ConfigError
    from clue.grounding import ground
    from clue.mapping.language_map import LanguageMap, MapFileError
    from clue.outputs import OutputPathError, check_image_file, check_output_file

    if not concept.strip() or len(concept) > 200:
        raise typer.BadParameter("give a short noun phrase (1 to 200 characters)",
                                 param_hint="CONCEPT")
    from clue.config.build import encoder_runtime

    try:
        cfg = resolve(config, sets)
        if png is not None:
            check_image_file(png, "--png")
        if rerun is not None:
            check_output_file(rerun, "--rerun", {".rrd"})
        lmap = LanguageMap.load(mapfile, runtime=encoder_runtime(cfg))
    except (MapFileError, OutputPathError, ConfigError) as e:
        raise _fail(str(e)) from None
    if robot is not None:
        try:
            xy = [float(v) for v in robot.split(",")]
        except ValueError:
            raise typer.BadParameter("expected X,Y", param_hint="--robot") from None
        if len(xy) != 2:
            raise typer.BadParameter("expected X,Y", param_hint="--robot")
        if not all(math.isfinite(v) and abs(v) <= 1e4 for v in xy):
            raise typer.BadParameter("X and Y must be finite numbers within 10 km of the "
                                     "map's origin", param_hint="--robot")
    else:
        xy = list(lmap.last_xy or (0.0, 0.0))
    result = ground(lmap, concept, np.array(xy), cfg.grounding)
    q = cfg.grounding.query_for(lmap)  # the map's own query settings unless set
    # Compact, and folded rather than cut where a terminal is narrow: a node's name and
    # coordinates are what the reader copies.
    t = Table(*(Column(h, overflow="fold") for h in (
              "id", "name", "focus x,y,z", "extent w×d×h", "vox", "conf", "viewpoint")),
              box=box.SIMPLE_HEAD, collapse_padding=True, pad_edge=False,
              title=escape(f"{concept!r} in {mapfile.name}: {len(result.candidates)} candidates")
                    + (f", {len(result.weak)} weak" if result.weak else ""))
    for c in [*result.candidates, *result.weak]:
        v = c.viewpoint_xy
        vp = f"- ({c.viewpoint_why})" if v is None else f"{v[0]:.2f},{v[1]:.2f}"
        t.add_row(str(c.id), escape(c.name) + (" (weak)" if c.weak else ""),
                  "{:.2f},{:.2f},{:.2f}".format(*c.focus_xyz),
                  "{:.2f}×{:.2f}×{:.2f}".format(*c.extent), str(c.size),
                  f"{c.confidence:.2f}", vp)
    console.print(t)
    # Below the table, not its caption: a caption wraps to the table's width.
    console.print(escape(f"{lmap.encoder.name} encoder, temperature {q.temperature:g}, against "
                         f"{', '.join(q.backgrounds_for(concept))}"), highlight=False)
    if result.candidates:
        console.print(f"tour from ({xy[0]:.2f}, {xy[1]:.2f}): "
                      f"{' -> '.join(str(i) for i in result.tour_order)} "
                      f"({result.tour_length:.1f} m)")
    if result.broadened_hint:
        console.print(f"[yellow]hint:[/] {escape(result.broadened_hint)}", highlight=False)
    rec = _recording("query", rerun, rerun_spawn)
    if rec is not None:
        rec.log_map(lmap, result.query.confidence if result.query is not None else None)
        rec.log_grounding(result)
        rec.close()
        if rerun is not None:
            console.print(f"recording -> [bold]{rerun}[/]")
    if png is not None:
        from clue.viz.map_plot import save_grounding_png

        save_grounding_png(lmap, result, png)
        console.print(f"-> [bold]{escape(str(png))}[/]")
