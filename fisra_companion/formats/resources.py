"""Where the shipped configuration files are: the repository's ``configs/``
(source checkout, editable install) or ``<prefix>/share/fisra-companion/``
(wheel install, where pyproject's data-files put them)."""

from __future__ import annotations

import sys
from pathlib import Path

_CANDIDATES = (
    Path(__file__).resolve().parents[2] / "configs",
    Path(sys.prefix) / "share" / "fisra-companion",
)


def config_path(relative: str) -> Path:
    """``configs/<relative>`` of the installation; the first candidate that exists."""
    for root in _CANDIDATES:
        p = root / relative
        if p.exists():
            return p
    return _CANDIDATES[0] / relative


def shipped_fis(name: str = "trained") -> Path:
    """``configs/fis/<name>.yaml``; falls back to the manual FIS until a trained one ships."""
    p = config_path(f"fis/{name}.yaml")
    if name == "trained" and not p.exists():
        return config_path("fis/manual.yaml")
    return p
