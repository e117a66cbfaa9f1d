"""Path arguments, for whoever reads a list of files (the evaluator, the report,
the trainer): a folder stands for its files of one pattern."""

from __future__ import annotations

from pathlib import Path

from fisra_companion.errors import UsageError


def expand_folders(items: list[str], pattern: str | tuple[str, ...], what: str = "") -> list[Path]:
    """Path arguments where a folder stands for its files matching ``pattern`` (or
    any of several), sorted; a folder without any is an error. Other items pass
    through unchecked, so the caller (or the loader) reports a missing file in its
    own words."""
    patterns = (pattern,) if isinstance(pattern, str) else pattern
    paths: list[Path] = []
    for item in items:
        p = Path(item)
        if p.is_dir():
            found = sorted({f for pat in patterns for f in p.glob(pat)})
            if not found:
                raise UsageError(
                    f"{what}{': ' if what else ''}{item}: no {', '.join(patterns)} files in this folder"
                )
            paths += found
        else:
            paths.append(p)
    return paths
