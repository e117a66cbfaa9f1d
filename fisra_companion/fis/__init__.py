"""Fuzzy inference: the ``fisra-fis/1`` file format and the vectorised engine.

>>> from fisra_companion.fis import load_fis
>>> fis = load_fis("configs/fis/manual.yaml")
>>> out = fis.evaluate({"bearing_deg": [10.0], ...})  # doctest: +SKIP
"""

from __future__ import annotations

from pathlib import Path

from fisra_companion.fis.engine import FIS
from fisra_companion.fis.io import FileFormatError, load_model, save_model

SHIPPED_DIR = Path(__file__).resolve().parents[2] / "configs" / "fis"


def load_fis(path: str | Path) -> FIS:
    """Load, validate and compile a FIS file."""
    return FIS(load_model(path))


__all__ = ["FIS", "SHIPPED_DIR", "FileFormatError", "load_fis", "load_model", "save_model"]
