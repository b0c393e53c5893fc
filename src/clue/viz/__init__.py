"""Seeing what happened: live views of an episode and pages made from its log.

- :mod:`~clue.viz.base`: :class:`EpisodeView`, what an episode shows a viewer as it runs.
- :mod:`~clue.viz.rerun_view`: the Rerun backend (``clue run --rerun``), loaded only when
  asked for, with the optional ``rerun-sdk`` (``pip install 'clue[rerun]'``).
- :mod:`~clue.viz.report`: one self-contained HTML page per episode, from its JSONL log.
- :mod:`~clue.bench.pages`: the ``index.html`` of each benchmark.
- :mod:`~clue.viz.html`: the page shell and helpers the pages share.
"""
