"""The configuration tree and what it builds.

- :mod:`~clue.config.tree`: :class:`ClueConfig`, one tree of every component's settings,
  from defaults, a YAML file, a command's options and ``--set`` overrides.
- :mod:`~clue.config.build`: the encoder, map, LLM, VLM and policy a config names.
- :mod:`~clue.config.specs`: the LLM and VLM spec strings (``openai:MODEL``, ``URL#MODEL``,
  ``record:SPEC:FILE``, ...) parsed into backends.
"""

from clue.config.tree import (
    BenchConfig,
    ClueConfig,
    ConfigError,
    config_keys,
    from_dict,
    load_config,
    parse_set,
    to_dict,
    to_yaml,
)

__all__ = ["BenchConfig", "ClueConfig", "ConfigError", "config_keys", "from_dict",
           "load_config", "parse_set", "to_dict", "to_yaml"]
