"""The one config tree: YAML round trip, overrides that change what they name, clear
errors (nearest key, expected type, file and line), and the config recorded in episode
logs and map headers."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from clue.app.cli import app
from clue.config import (
    ClueConfig,
    ConfigError,
    config_keys,
    from_dict,
    load_config,
    parse_set,
    to_dict,
    to_yaml,
)
from clue.episode.log import read_log
from clue.mapping.language_map import LanguageMap

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).parent.parent


def _changed() -> ClueConfig:
    return from_dict({"seed": 3, "map": {"voxel_size": 0.05, "max_depth": 8.0},
                      "grounding": {"min_confidence": 0.7,
                                    "query": {"background": ["thing", "floor"]}},
                      "episode": {"budget": 15, "look_around_first": False},
                      "llm": {"spec": "openai:gpt-5.1", "temperature": 0.2},
                      "encoder": {"name": "clip", "path": "/models/clip"},
                      "bench": {"seeds": 2, "workers": 3}})


def test_yaml_round_trip_through_the_cli(tmp_path: Path) -> None:
    cfg = _changed()
    assert cfg.grounding.query is not None and cfg.grounding.query.background == ("thing",
                                                                                 "floor")
    f = tmp_path / "c.yaml"
    f.write_text(to_yaml(cfg), encoding="utf-8")
    assert load_config(f) == cfg  # YAML -> config -> YAML -> config
    shown = CliRunner().invoke(app, ["config", "show", "--config", str(f)])
    assert shown.exit_code == 0, shown.output
    assert shown.stdout == to_yaml(cfg)
    assert from_dict(yaml.safe_load(shown.stdout)) == cfg
    # --set goes on top of the file, and options on top of the file too
    over = CliRunner().invoke(app, ["config", "show", "--config", str(f),
                                    "--set", "episode.budget=4", "--set", "grounding.query=null"])
    assert over.exit_code == 0, over.output
    back = from_dict(yaml.safe_load(over.stdout))
    assert back.episode.budget == 4 and back.grounding.query is None and back.seed == 3
    assert load_config(f, options={"episode.budget": 9, "seed": None}).episode.budget == 9


def test_the_shipped_default_config_is_the_defaults() -> None:
    """configs/default.yaml cannot rot: it must be exactly what `clue config show` prints."""
    path = ROOT / "configs" / "default.yaml"
    body = "".join(line for line in path.read_text(encoding="utf-8").splitlines(True)
                   if not line.startswith("#"))
    assert body == to_yaml(ClueConfig())
    assert load_config(path) == ClueConfig()


def test_keys_list_every_leaf_with_its_default() -> None:
    keys = {k: (tp, d) for k, tp, d in config_keys()}
    assert keys["map.voxel_size"] == ("float", 0.1)
    assert keys["episode.budget"] == ("int", 20)
    assert keys["grounding.query"] == ("QueryConfig | None", None)
    assert keys["grounding.query.temperature"] == ("float", 0.1)
    flat = to_dict(ClueConfig())
    for key in keys:  # every listed key is settable
        if key != "grounding.query" and not key.startswith("grounding.query."):
            head, _, leaf = key.rpartition(".")
            section = flat
            for part in filter(None, head.split(".")):
                section = section[part]
            assert leaf in section


@pytest.mark.parametrize(("item", "message"), [
    ("map.voxl_size=0.05", "unknown key 'map.voxl_size'; did you mean 'map.voxel_size'?"),
    ("episod.budget=3", "did you mean 'episode.budget'?"),
    ("zzz=1", "unknown key 'zzz' (see 'clue config keys')"),
    ("episode.budget=abc", "episode.budget: expected int, got 'abc'"),
    ("episode.budget=2.5", "episode.budget: expected int, got 2.5"),
    ("episode.look_around_first=1", "episode.look_around_first: expected bool, got 1"),
    ("llm.spec=3", "llm.spec: expected str, got 3"),
    ("map.voxel_size=-1", "map.voxel_size: expected 0.02 to 2 m, got -1"),
    ("map.grid_resolution=0.0001", "map.grid_resolution: expected 0.02 to 2 m, got 0.0001"),
    ("llm.max_tries=1000000", "llm.max_tries: expected 1 to 20, got 1000000"),
    ("llm.timeout_s=1e300", "llm.timeout_s: expected 0.1 to 3600 s, got 1e+300"),
    ("grounding.query.min_samples=-1", "grounding.query.min_samples: expected 1 to 100000"),
    ("map.voxel_size=.nan", "map.voxel_size: expected a finite number"),
    ("map=3", "map: expected a mapping of MapConfig settings"),
    ("episode.budget", "expected KEY=VALUE"),
    ("encoder.name=foo", "encoder.name: 'foo' is no encoder"),
])
def test_bad_overrides_say_which_key_and_why(item: str, message: str) -> None:
    with pytest.raises(ConfigError) as e:
        load_config(None, [item])
    assert message in str(e.value)


def test_every_key_has_bounds_and_they_are_enforced() -> None:
    """Issue 31: bounds on every config key, declared once (config.tree.BOUNDS)."""
    from clue.config.tree import BOUNDS, UNBOUNDED

    keys = [k for k, _, _ in config_keys()]
    assert sorted(set(keys) - set(BOUNDS) - set(UNBOUNDED)) == []
    assert not set(BOUNDS) - set(keys)  # no bound for a key that is gone
    for key, b in BOUNDS.items():
        if b.lo is None:
            continue
        ok = load_config(None, [f"{key}={b.lo}", f"{key}={b.hi}"])  # both ends are fine
        assert ok is not None
        below = b.lo - 1 if float(b.lo).is_integer() else b.lo / 10
        with pytest.raises(ConfigError, match=f"{key}: expected"):
            load_config(None, [f"{key}={below}"])
    with pytest.raises(ConfigError, match=r"robot_height \(0.3 m\) must be above"):
        load_config(None, ["map.floor_max=0.5", "map.robot_height=0.3"])


def test_set_values_are_yaml_scalars() -> None:
    assert parse_set("llm.spec=openai:gpt-5.1") == ("llm.spec", "openai:gpt-5.1")
    assert parse_set("llm.spec=http://localhost:8000/v1#qwen") == (
        "llm.spec", "http://localhost:8000/v1#qwen")
    cfg = load_config(None, ["map.voxel_size=5e-2", "llm.temperature=null",
                             "episode.look_around_first=false", "map.max_depth=12"])
    assert cfg.map.voxel_size == 0.05 and cfg.llm.temperature is None
    assert cfg.episode.look_around_first is False and cfg.map.max_depth == 12.0


def test_bad_files_name_the_file_and_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("map:\n  voxel_size: 0.1\n  stride: [1,\n", encoding="utf-8")
    with pytest.raises(ConfigError, match=r"bad\.yaml line \d+: not valid YAML"):
        load_config(bad)
    typo = tmp_path / "typo.yaml"
    typo.write_text("episode:\n  budgets: 3\n", encoding="utf-8")
    with pytest.raises(ConfigError, match=r"typo\.yaml: unknown key 'episode\.budgets'; "
                                          r"did you mean 'episode\.budget'\?"):
        load_config(typo)
    listed = tmp_path / "list.yaml"
    listed.write_text("- 1\n- 2\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="expected a mapping of sections"):
        load_config(listed)
    with pytest.raises(ConfigError, match="no such config file"):
        load_config(tmp_path / "missing.yaml")
    empty = tmp_path / "empty.yaml"
    empty.write_text("", encoding="utf-8")
    assert load_config(empty) == ClueConfig()


def test_a_misspelt_key_on_the_command_line_is_one_error_line(tmp_path: Path) -> None:
    """Through the real entry point: no traceback, exit status 2, the nearest key."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    p = subprocess.run([sys.executable, "-c", "from clue.app.cli import main; main()", "run",
                        "find the barrel", "--env", str(DATA / "tiny.yaml"),
                        "--log", str(tmp_path), "--set", "episode.budgt=3"],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 2, p.stderr
    assert "Traceback" not in p.stderr
    assert "unknown key 'episode.budgt'; did you mean 'episode.budget'?" in p.stderr
    assert not list(tmp_path.iterdir())  # failed before the episode started


def test_an_encoder_folder_that_does_not_load_is_one_error_line(tmp_path: Path) -> None:
    """encoder.* set for an episode (or a prior map) with no model there: the factory's
    config error, not a traceback from inside the episode."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    p = subprocess.run([sys.executable, "-c", "from clue.app.cli import main; main()", "run",
                        "find the barrel", "--env", str(DATA / "tiny.yaml"), "-q",
                        "--log", str(tmp_path / "runs"), "--set", "encoder.name=clip",
                        "--set", f"encoder.path={tmp_path / 'nowhere'}"],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 2, p.stderr
    assert "Traceback" not in p.stderr
    assert "encoder 'clip'" in p.stderr and "no CLIP model folder" in p.stderr


def test_set_budget_stops_the_episode_and_the_config_is_in_the_log(tmp_path: Path) -> None:
    r = CliRunner().invoke(app, ["run", "--task", str(DATA / "tiny_task.yaml"), "-q",
                                 "--log", str(tmp_path), "--set", "episode.budget=3",
                                 "--set", "grounding.min_confidence=0.7"])
    assert r.exit_code == 0, r.output
    (log,) = tmp_path.glob("*.jsonl")
    records = read_log(log)
    steps = [x for x in records if x["type"] == "step"]
    # Unbudgeted, the tiny task takes more (queries, a grasp, a place, an inspection and
    # the answer: test_episode.py); with 3 the rule policy must answer at its last step.
    assert len(steps) == 3
    end = next(x for x in records if x["type"] == "end")
    assert end["actions"] == 3 and not any(s["action"].startswith("place(") for s in steps)
    start = records[0]
    assert start["type"] == "start" and start["budget"] == 3
    assert start["config"]["episode"]["budget"] == 3
    assert start["config"]["grounding"]["min_confidence"] == 0.7
    assert from_dict(start["config"]) == load_config(
        None, ["episode.budget=3", "grounding.min_confidence=0.7"])


def test_set_map_changes_the_map_built_and_its_header(tmp_path: Path) -> None:
    out = tmp_path / "tiny.map"
    r = CliRunner().invoke(app, ["map", "build", str(DATA / "tiny.yaml"), "--out", str(out),
                                 "-q", "--set", "map.voxel_size=0.2", "--seed", "2"])
    assert r.exit_code == 0, r.output
    lmap = LanguageMap.load(out)
    assert lmap.config.voxel_size == 0.2 and lmap.voxels.voxel_size == 0.2
    assert len(lmap.voxels) > 0
    assert lmap.settings is not None
    assert lmap.settings["map"]["voxel_size"] == 0.2 and lmap.settings["seed"] == 2
    assert lmap.config.max_depth == 10.0  # unset: the (indoor) camera's range
    bad = CliRunner().invoke(app, ["map", "build", str(DATA / "tiny.yaml"), "--out",
                                   str(tmp_path / "x.map"), "--set", "map.voxel_sise=0.2"])
    assert bad.exit_code == 2
    assert "did you mean 'map.voxel_size'?" in bad.stderr
    assert not (tmp_path / "x.map").exists()


def test_map_build_and_episodes_share_the_outdoor_settings() -> None:
    """One factory: unset map.max_depth / grid_resolution come from the camera and the
    scene, so `clue map build outdoor` fuses up to 20 m like an outdoor episode."""
    from clue.config.build import make_map
    from clue.world.scene import resolve_scene
    from clue.world.sim import SimWorld

    scene = resolve_scene("outdoor")
    with SimWorld(scene) as world:
        lmap = make_map(world, ClueConfig())
        assert lmap.config.max_depth == world.camera_config.max_depth == 20.0
        assert lmap.config.grid_resolution == scene.grid_resolution
        set_ = make_map(world, load_config(None, ["map.max_depth=7"]))
        assert set_.config.max_depth == 7.0 and set_.voxels.max_depth == 7.0


def test_maps_without_settings_still_load(tmp_path: Path) -> None:
    """A map saved before the config was kept in the header (no 'settings')."""
    from clue.mapping.encoders.sim import SimEncoder

    path = LanguageMap(SimEncoder()).save(tmp_path / "old.map")
    with np.load(path) as z:
        data = {k: z[k] for k in z.files}
    header = json.loads(data["header"].tobytes().decode())
    assert "settings" not in header and header["config"]["max_depth"] == 10.0
    m = LanguageMap.load(path)
    assert m.settings is None and m.config.max_depth == 10.0
    header["settings"] = "not an object"
    data["header"] = np.frombuffer(json.dumps(header).encode(), np.uint8)
    with (tmp_path / "bad.map").open("wb") as fh:
        np.savez(fh, **data)
    from clue.mapping.language_map import MapFileError

    with pytest.raises(MapFileError, match="'settings' must be an object"):
        LanguageMap.load(tmp_path / "bad.map")
