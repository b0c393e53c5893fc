"""Encoder backends, registered by name and imported only when chosen, so that an
optional dependency (OpenCLIP, a transformers model) loads only for the backend that needs it.

Adding a backend: subclass :class:`~clue.mapping.encoders.base.Encoder` in a module
here, give it a unique ``name`` and a ``spec()`` that rebuilds it, and add one line to
:data:`BACKENDS`.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

from clue.mapping.encoders.base import Encoder

#: name -> "module:Class"
BACKENDS: dict[str, str] = {
    "sim": "clue.mapping.encoders.sim:SimEncoder",
    "openclip": "clue.mapping.encoders.openclip:OpenClipEncoder",
    "clip": "clue.mapping.encoders.hf_clip:HFClipEncoder",
}


def make_encoder(name: str, **kwargs: Any) -> Encoder:
    """Build the backend ``name`` (a key of :data:`BACKENDS`) with ``kwargs``."""
    if name not in BACKENDS:
        raise ValueError(f"unknown encoder {name!r} (have: {', '.join(sorted(BACKENDS))})")
    module, cls = BACKENDS[name].split(":")
    enc: Encoder = getattr(import_module(module), cls)(**kwargs)
    return enc


def encoder_from_spec(spec: dict[str, Any]) -> Encoder:
    """Rebuild an encoder from :meth:`Encoder.spec` (as stored in a map file)."""
    args = dict(spec)
    return make_encoder(str(args.pop("name", "")), **args)


__all__ = ["BACKENDS", "Encoder", "encoder_from_spec", "make_encoder"]
