"""``clue sim serve --rosbridge PORT ENV``: the simulator served over rosbridge, so that
``clue run --robot rosbridge://HOST:PORT`` drives it as it would drive a ROS robot."""

from __future__ import annotations

import re
import signal
import subprocess
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console

from clue.app.config_cmd import ConfigFile, SetItems, resolve

sim_app = typer.Typer(no_args_is_help=True, help="The simulator as a robot to connect to.")


@sim_app.command("serve")
def serve(
    env: Annotated[str, typer.Argument(help="built-in environment or scene file")],
    rosbridge: Annotated[int, typer.Option(
        "--rosbridge", min=0, max=65535,
        help="serve rosbridge v2 (WebSocket) on this port (0: any free port, printed)")],
    host: Annotated[str, typer.Option(help="address to listen on")] = "127.0.0.1",
    seed: Annotated[int | None, typer.Option(
        min=0, help="the robot starts where an episode of this seed does (config seed; a "
                    "client's episode resets it to its own)")] = None,
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """Serve ENV's simulated robot: camera topics, /tf, Nav2's NavigateToPose,
    ComputePathToPose and Spin, grasp and place actions (names: the config's robot.*),
    and the simulator-only /clue/instance, /clue/sim/reset and /clue/sim/state.

    Runs until interrupted (Ctrl-C, SIGTERM)."""
    from clue.robot.served import SimServer
    from clue.ros import RosDataError
    from clue.world.scene import resolve_scene

    cfg = resolve(config, sets, {"seed": seed})
    scene = resolve_scene(env)
    server = SimServer(scene, seed=cfg.seed, host=host, port=rosbridge, names=cfg.robot)
    try:
        port = server.start()
    except (OSError, RosDataError, RuntimeError) as e:
        Console(stderr=True).print(f"[red]error:[/] cannot serve on {host}:{rosbridge}: {e}",
                                   highlight=False, soft_wrap=True)
        raise typer.Exit(2) from None
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    # One line that says where, flushed: a script that started the server waits for it.
    print(f"serving {scene.name} on rosbridge://{host}:{port} (Ctrl-C stops)", flush=True)
    try:
        while not stop.wait(0.5):
            pass
    finally:
        server.stop()


@contextmanager
def served_simulator(env: str, *, seed: int = 0, sets: Sequence[str] = (),
                     timeout_s: float = 120.0) -> Iterator[str]:
    """``clue sim serve --rosbridge 0 ENV`` in a process of its own for the block;
    yields its ``rosbridge://`` URL (tests, ``clue bench perf``). The server is stopped
    (SIGTERM, then SIGKILL) when the block ends."""
    cmd = [sys.executable, "-m", "clue.app.cli", "sim", "serve", env, "--rosbridge", "0",
           "--seed", str(seed), *(a for s in sets for a in ("--set", s))]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = _first_line(proc, timeout_s)
        m = re.search(r"rosbridge://[^\s]+", line)
        if m is None:
            err = proc.stderr.read() if proc.poll() is not None and proc.stderr else ""
            raise RuntimeError(f"clue sim serve did not start: {line or err}".strip())
        yield m.group(0)
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(10)


def _first_line(proc: subprocess.Popen[str], timeout_s: float) -> str:
    """The server's first line on stdout, or "" if it gives none in time or exits."""
    got: list[str] = []
    reader = threading.Thread(target=lambda: got.append(proc.stdout.readline()
                                                        if proc.stdout else ""), daemon=True)
    reader.start()
    reader.join(timeout_s)
    return got[0].strip() if got else ""


def rosbridge_perf_apart() -> dict[str, float | bool]:
    """:func:`rosbridge_perf` in a fresh process of its own (``clue bench perf``): the
    figures before it leave threads behind (torch's pool of the encoder benchmark
    spins on after its work) that take a core from the served simulator, which needs
    both (it renders while the client decodes), and not from the direct episode."""
    from clue.bench.scale import in_child

    return in_child(rosbridge_perf)


def rosbridge_perf(task_id: str = "lab_hazardous_barrel", repeats: int = 5
                   ) -> dict[str, float | bool]:
    """One benchmark task's episode run directly and through ``clue sim serve`` (its own
    process), alternately ``repeats`` times after a warm-up of each: the fastest wall
    time of each, their ratio (``rosbridge_step_overhead``, goal <= 1.2) and whether the
    two took the same actions with the same results and outcome."""
    import tempfile
    import time

    from clue.app.robot_run import robot_episode
    from clue.app.run import run_episode
    from clue.bench.tasks import load_tasks
    from clue.config import ClueConfig
    from clue.config.tree import with_values
    from clue.episode.log import read_log

    task = load_tasks([task_id])[0]
    direct_cfg = ClueConfig()
    times: dict[str, list[float]] = {"direct": [], "served": []}
    same = True
    with tempfile.TemporaryDirectory(prefix="clue-perf-") as tmp, \
            served_simulator(task.env) as url:
        served_cfg = with_values(direct_cfg, {"robot.kind": "rosbridge", "robot.url": url})
        for i in range(repeats + 1):  # the first round warms both up
            logs = {}
            for how in ("direct", "served"):
                log = Path(tmp) / f"{how}-{i}.jsonl"
                t0 = time.perf_counter()
                if how == "direct":
                    run = run_episode(task.instruction, task.env, config=direct_cfg, task=task,
                                      log_path=log)
                else:
                    run = robot_episode(task.instruction, task.scene(), config=served_cfg,
                                        task=task, log_path=log)
                if i > 0:
                    times[how].append(time.perf_counter() - t0)
                logs[how] = ([(r["action"], r["result"]) for r in read_log(log)
                              if r["type"] == "step"],
                             run.grade.success if run.grade else None)
            same = same and logs["direct"] == logs["served"]
    direct, served = min(times["direct"]), min(times["served"])
    return {"rosbridge_direct_episode_s": round(direct, 2),
            "rosbridge_served_episode_s": round(served, 2),
            "rosbridge_step_overhead": round(served / direct, 3),
            "rosbridge_same_episode": same}
