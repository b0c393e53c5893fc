"""The front door: every command, and the wiring that builds a run's parts from a config."""
