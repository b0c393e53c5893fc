"""``clue bench merge``: the results stores of several runs or machines joined into one
folder, with the tables of the union.

Rows are taken in the order the folders are given; a key (method, task, seed, budget,
models, config hash) found again is kept once, the first folder's row, and counted (and
counted as a conflict when the two rows' outcomes differ). Each row's files (log,
pictures, recordings, report) are copied into the new folder, so it stands alone: it
can be shared, resumed (``clue bench tasks --resume``) or merged again. Two folders'
episodes of different settings may share a file name (two budgets, run apart); the
later one is renamed with its setting's tag, its log's picture names with it.
"""

from __future__ import annotations

import shutil
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from clue.bench.records import BenchResults, EpisodeRecord
from clue.bench.store import (
    STORE_FILE,
    Store,
    key_of,
    log_in,
    order_rows,
    read_configs,
    read_rows,
    read_store,
    recording_path,
    setting_of,
    settings_in,
)
from clue.bench.sweep import PARTS


class MergeError(ValueError):
    """Folders that cannot be merged as asked; the message says why."""


def _outcome(r: EpisodeRecord) -> tuple[object, ...]:
    return (r.success, r.reason, r.answered, r.end_reason, r.actions, r.error)


def _copy_episode(src_dir: Path, rec: EpisodeRecord, dst_log: Path) -> None:
    """``rec``'s log, pictures, recordings and report from ``src_dir`` to ``dst_log``
    (its folder's output layout). A renamed log has its picture names rewritten."""
    from clue.bench.pages import report_path
    from clue.episode.log import asset_dir

    src = log_in(src_dir, rec)
    if not src.is_file():
        return  # the episode raised before its first record: nothing to copy
    dst_log.parent.mkdir(parents=True, exist_ok=True)
    renamed = src.stem != dst_log.stem
    if renamed:
        old, new = f'"{asset_dir(src).name}/', f'"{asset_dir(dst_log).name}/'
        dst_log.write_text(src.read_text(encoding="utf-8").replace(old, new),
                           encoding="utf-8")
    else:
        shutil.copy2(src, dst_log)
    if asset_dir(src).is_dir():
        shutil.copytree(asset_dir(src), asset_dir(dst_log), dirs_exist_ok=True)
    for part in PARTS:
        if recording_path(src, part).is_file():
            shutil.copy2(recording_path(src, part), recording_path(dst_log, part))
    report = report_path(src_dir, rec.method, src)
    if not renamed and report.is_file():  # else the index makes it from the log
        dst_report = report_path(dst_log.parents[2], rec.method, dst_log)
        dst_report.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(report, dst_report)


def merge_stores(folders: Sequence[Path], out: Path) -> BenchResults:
    """Join the stores of ``folders`` into a new store in ``out``, with their files,
    tables, CSV, JSON and ``index.html``; ``meta`` counts the duplicates and
    conflicts."""
    from clue.bench.pages import tasks_index
    from clue.bench.tables import write_outputs

    t0 = time.perf_counter()
    if not folders:
        raise MergeError("give at least one folder to merge")
    for f in folders:
        if f.resolve() == out.resolve():
            raise MergeError(f"--out {out} is one of the folders merged; name a new folder")
    if (out / STORE_FILE).is_file() and read_rows(out / STORE_FILE)[0]:
        raise MergeError(f"--out {out} holds a results store already; name a new folder "
                         "(or merge it too, into a new one)")
    kept: list[tuple[EpisodeRecord, Path]] = []
    seen: dict[tuple[str, str, int, int, str, str, str], EpisodeRecord] = {}
    duplicates = conflicts = 0
    configs: dict[str, dict[str, object]] = {}
    for folder in folders:
        configs.update(read_configs(folder))
        for r in read_store(folder):
            k = key_of(r)
            if k in seen:
                duplicates += 1
                conflicts += _outcome(seen[k]) != _outcome(r)
                continue
            seen[k] = r
            kept.append((r, folder))
    store = Store(out)
    for digest, hashed in configs.items():
        store.add_config(digest, hashed)
    folder_of = {id(r): f for r, f in kept}
    taken: set[Path] = set()
    for r in order_rows([r for r, _ in kept]):
        rel = Path(*Path(r.log).parts[-3:])
        if rel in taken:
            stem = rel.stem.split("@")[0] + "@" + setting_of(r).tag()
            rel = rel.with_name(f"{stem}.jsonl")
        taken.add(rel)
        _copy_episode(folder_of[id(r)], r, out / rel)
        store.append(replace(r, log=str(out / rel)))
    rows = store.rows
    settings = settings_in(rows)
    budgets = list(dict.fromkeys(s.budget for s in settings))
    results = BenchResults(
        episodes=rows, methods=list(dict.fromkeys(r.method for r in rows)),
        task_ids=list(dict.fromkeys(r.task_id for r in rows)),
        llm=", ".join(dict.fromkeys(s.llm for s in settings)),
        vlm=", ".join(dict.fromkeys(s.vlm for s in settings)), workers=1,
        wall_s=time.perf_counter() - t0, out_dir=out,
        meta={"merged": [str(f) for f in folders], "duplicates": duplicates,
              "conflicts": conflicts, "interrupted": False,
              "budget": budgets[0] if len(budgets) == 1 else ", ".join(map(str, budgets)),
              "seeds": len({r.seed for r in rows})})
    write_outputs(results, out)
    tasks_index(results, out)
    return results
