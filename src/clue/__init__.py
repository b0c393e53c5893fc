"""CLUE: closed-loop contextual uncertainty resolution for underspecified robot tasks."""

__version__ = "0.1.0"
