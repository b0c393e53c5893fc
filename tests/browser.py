"""Open a page in headless Chromium as a user would: a screenshot, and every message the
page wrote to the browser console (errors, failed loads). Debian's ``chromium`` package
(``make test`` installs it where apt is available)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

# Chromium logs console messages of the page as  ...:INFO:CONSOLE(12)] "text", source: ...
_CONSOLE = re.compile(r":CONSOLE(?::\d+|\(\d+\))\]\s*(.*)")


def chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


@dataclass
class Rendered:
    screenshot: Path
    console: list[str]  # every console message; a clean page has none


def render(page: Path, screenshot: Path, width: int = 1280, height: int = 1600) -> Rendered:
    exe = chromium()
    assert exe is not None, "chromium is not installed (apt-get install -y chromium)"
    # A profile of its own: no state from (or into) any other run.
    profile = screenshot.parent / f".{screenshot.stem}-profile"
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           "--no-first-run", f"--user-data-dir={profile}", "--enable-logging=stderr", "--v=0",
           f"--window-size={width},{height}", f"--screenshot={screenshot}",
           page.resolve().as_uri()]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)
    assert screenshot.is_file(), f"no screenshot (rc {proc.returncode}): {proc.stderr[-2000:]}"
    console = [m.group(1) for line in proc.stderr.splitlines() if (m := _CONSOLE.search(line))]
    keep = os.environ.get("CLUE_SCREENSHOTS")  # a folder to keep screenshots in, to look at
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        shutil.copyfile(screenshot, Path(keep) / screenshot.name)
    return Rendered(screenshot, console)


def blank_reason(png: Path) -> str | None:
    """Why a screenshot looks blank (one colour, or almost nothing drawn), else None."""
    from PIL import Image

    g = np.asarray(Image.open(png).convert("L"), np.float64)
    if g.std() < 8:
        return f"almost one colour (std {g.std():.1f})"
    ink = float((g < 128).mean())  # text, lines, pictures
    if ink < 0.01:
        return f"almost nothing drawn ({100 * ink:.2f} % dark pixels)"
    return None
