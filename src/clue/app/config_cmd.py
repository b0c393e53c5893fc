"""``clue config``: the effective configuration and its keys; and the ``--config`` /
``--set`` options every command that builds parts shares."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

if TYPE_CHECKING:
    from clue.config import ClueConfig

ConfigFile = Annotated[Path | None, typer.Option(
    "--config", help="YAML config file (see 'clue config show'); the command's options "
                     "and --set override it")]
SetItems = Annotated[list[str] | None, typer.Option(
    "--set", help="KEY=VALUE override of one config key, repeatable, e.g. --set "
                  "episode.budget=15 --set map.voxel_size=0.05 (keys: 'clue config keys')")]

config_app = typer.Typer(no_args_is_help=True,
                         help="The configuration tree: defaults, files, overrides.")


def resolve(path: Path | None, sets: list[str] | None,
            options: dict[str, Any] | None = None) -> ClueConfig:
    """The effective :class:`~clue.config.ClueConfig` of a command: defaults, ``path``,
    the given options (dotted keys; None: not given), then ``sets``. A bad file, key or
    value is a :class:`~clue.config.ConfigError` (one line from the CLI's entry point)."""
    from clue.config import load_config

    return load_config(path, sets or (), options)


@config_app.command("show")
def show(config: ConfigFile = None, sets: SetItems = None) -> None:
    """Print the effective config as YAML.

    A file to start from: clue config show > my.yaml"""
    from clue.config import to_yaml

    print(to_yaml(resolve(config, sets)), end="")


@config_app.command("keys")
def keys() -> None:
    """Every key with its type, default and bounds, one a line (for --set and config
    files)."""
    import json

    from clue.config import config_keys
    from clue.config.tree import BOUNDS

    rows = [(key, tp, json.dumps(list(d) if isinstance(d, tuple) else d),
             BOUNDS[key].describe() if key in BOUNDS else "")
            for key, tp, d in config_keys()]
    wide = [max(len(r[i]) for r in rows) for i in range(3)]
    for key, tp, default, bound in rows:
        print(f"{key:<{wide[0]}}  {tp:<{wide[1]}}  {default:<{wide[2]}}  {bound}".rstrip())
