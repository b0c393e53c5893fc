"""``clue bench scale``: a scene's map built exact and compressed, side by side.

For each kind of map (``exact``: ``map.compress_after`` unset; ``compressed``: set to 0,
so voxels become codes as soon as the camera leaves them behind), three phases, each in
a child process of its own so that one phase's memory does not hide another's (a peak
is the child's maximum resident set, imports included):

1. **build**: the standard look-around and survey (:func:`clue.mapping.survey.survey`)
   into the map, saved to a temporary file: ``voxels``, ``frames``, ``build_s``,
   ``build_peak_gb``, ``file_mb``;
2. **load**: :meth:`LanguageMap.load` of that file: ``load_s``, ``load_peak_gb`` and
   ``bytes_per_voxel`` (what the loaded map holds in memory, index and codebooks
   included, over its voxels);
3. **ground**: :func:`clue.grounding.ground` of every object category of the scene
   from where the survey ended, on the loaded map: ``ground_ms_median`` and
   ``ground_ms_max`` (each category once, after one warm-up query and once every
   concept's text is embedded: the text encoder's time is not the map's),
   ``ground_peak_gb``,
   then that map's ``grounding`` figures as ``clue bench grounding`` gives them
   (:func:`clue.bench.grounding.evaluate_grounding` on the loaded map).

Everything else comes from the config (``map.*``, ``encoder.*``, ``seed``), the same for
both maps.
"""

from __future__ import annotations

import json
import math
import multiprocessing
import resource
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from clue.config import ClueConfig
from clue.config.tree import from_dict, to_dict

KINDS: dict[str, int | None] = {"exact": None, "compressed": 0}  # map.compress_after


def _peak_gb() -> float:
    """This process's maximum resident set so far (Linux reports kilobytes)."""
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6, 3)


def _build(env: str, config: dict[str, Any], path: str, spacing: float | None
           ) -> dict[str, Any]:
    from clue.bench.grounding import _Recorder, _Seen
    from clue.config.build import make_map
    from clue.mapping.survey import survey
    from clue.robot.sim import SimRobot
    from clue.world.scene import resolve_scene
    from clue.world.sim import SimWorld

    cfg = from_dict(config)
    t0 = time.perf_counter()
    with SimWorld(resolve_scene(env)) as world:
        robot = SimRobot(world)
        seen = _Seen.empty()
        lmap = make_map(world, cfg)
        stats = survey(_Recorder(robot, seen, world.truth.instance_names,
                                 world.truth.n_objects), lmap, world.occupancy(), spacing)
        start = robot.pose().xy
    lmap.save(path)
    build_s = time.perf_counter() - t0
    return {"voxels": len(lmap.voxels), "frames": stats.frames, "build_s": round(build_s, 1),
            "build_peak_gb": _peak_gb(), "file_mb": round(Path(path).stat().st_size / 1e6, 1),
            "nearest": seen.nearest, "start": [float(start[0]), float(start[1])]}


def _load(path: str) -> dict[str, Any]:
    from clue.mapping.language_map import LanguageMap

    t0 = time.perf_counter()
    lmap = LanguageMap.load(path)
    load_s = time.perf_counter() - t0
    return {"load_s": round(load_s, 2), "load_peak_gb": _peak_gb(),
            "bytes_per_voxel": round(lmap.voxels.nbytes / max(len(lmap.voxels), 1), 1)}


def _ground(env: str, config: dict[str, Any], path: str, nearest: dict[str, float],
            start: list[float]) -> dict[str, Any]:
    from clue.bench.grounding import evaluate_grounding
    from clue.grounding import ground
    from clue.mapping.language_map import LanguageMap
    from clue.mapping.query import query_texts
    from clue.world.scene import resolve_scene

    cfg = from_dict(config)
    lmap = LanguageMap.load(path)
    categories = sorted({o.category for o in resolve_scene(env).objects})
    xy = np.asarray(start, np.float64)
    # Warm-up: the compiled kernels, and every text the queries embed (the text
    # encoder's cost is the encoder's, the same for any map; what is timed is the map's).
    query = cfg.grounding.query_for(lmap)
    lmap.encoder.encode_text([t for c in categories for t in query_texts(c, query)])
    ground(lmap, categories[0], xy, cfg.grounding)
    times = []
    for c in categories:
        t0 = time.perf_counter()
        ground(lmap, c, xy, cfg.grounding)
        times.append(1e3 * (time.perf_counter() - t0))
    peak = _peak_gb()
    figures = evaluate_grounding(env, config=cfg, prebuilt=(lmap, nearest, (xy[0], xy[1])))
    return {"ground_ms_median": round(float(np.median(times)), 1),
            "ground_ms_max": round(float(max(times)), 1), "ground_peak_gb": peak,
            "grounding": figures}


def in_child(fn: Callable[..., dict[str, Any]], *args: Any) -> dict[str, Any]:
    """``fn(*args)`` in a fresh (spawned) process, so its peak memory (and the threads
    and caches it leaves) is its own."""
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=1, mp_context=ctx) as pool:
        return pool.submit(fn, *args).result()


def run_scale(env: str, config: ClueConfig | None = None, spacing: float | None = None,
              kinds: tuple[str, ...] = tuple(KINDS),
              progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """The figures of the module docstring for each of ``kinds``, as one dict."""
    config = config or ClueConfig()
    out: dict[str, Any] = {"env": env}
    with tempfile.TemporaryDirectory(prefix="clue-scale-") as tmp:
        for kind in kinds:
            data = to_dict(config)
            data["map"]["compress_after"] = KINDS[kind]
            path = str(Path(tmp) / f"{kind}.map")
            if progress is not None:
                progress(f"{kind}: build")
            built = in_child(_build, env, data, path, spacing)
            nearest, start = built.pop("nearest"), built.pop("start")
            if progress is not None:
                progress(f"{kind}: load")
            loaded = in_child(_load, path)
            if progress is not None:
                progress(f"{kind}: ground")
            grounded = in_child(_ground, env, data, path, nearest, start)
            out[kind] = {**built, **loaded, **grounded}
            Path(path).unlink()
    return out


def summary_rows(result: dict[str, Any]) -> list[tuple[str, ...]]:
    """(figure, exact, compressed) rows for a table."""
    keys = ("voxels", "bytes_per_voxel", "file_mb", "build_s", "build_peak_gb", "load_s",
            "load_peak_gb", "ground_ms_median", "ground_ms_max")
    kinds = [k for k in KINDS if k in result]
    rows = [(k, *(_cell(result[kind].get(k)) for kind in kinds)) for k in keys]
    for g in ("recall", "recall_near", "recall_small", "purity", "twins", "viewpoint_ok",
              "focus_ok"):
        rows.append((f"grounding.{g}", *(_cell(result[kind]["grounding"].get(g))
                                         for kind in kinds)))
    return rows


def _cell(v: Any) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return json.dumps(v)
