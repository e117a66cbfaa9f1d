"""Strict reading of YAML documents: every error names the file, the key path
and what was expected, on one line. Shared by the scenario and FIS loaders."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import yaml


class FileFormatError(ValueError):
    """A file that does not follow its schema. ``str()`` is a one-line message."""


_MISSING = object()


class Node:
    """A value inside a document, with the path that reached it (``aircraft[1].start``)."""

    def __init__(self, value: Any, source: str, path: str = ""):
        self.value = value
        self.source = source
        self.path = path

    def error(self, expected: str) -> FileFormatError:
        where = self.path or "(top level)"
        return FileFormatError(f"{self.source}: {where}: {expected}")

    def child_path(self, key) -> str:
        if isinstance(key, int):
            return f"{self.path}[{key}]"
        return f"{self.path}.{key}" if self.path else str(key)

    def mapping(self, allowed: set[str] | None = None) -> Node:
        if not isinstance(self.value, dict):
            raise self.error(f"expected a mapping, got {_kind(self.value)}")
        if allowed is not None:
            for key in self.value:
                if key not in allowed:
                    raise Node(None, self.source, self.child_path(key)).error(
                        f"unknown key; expected one of {sorted(allowed)}"
                    )
        return self

    def items(self):
        self.mapping()
        for key, value in self.value.items():
            yield str(key), Node(value, self.source, self.child_path(key))

    def list(self) -> list[Node]:
        if not isinstance(self.value, list):
            raise self.error(f"expected a list, got {_kind(self.value)}")
        return [Node(v, self.source, self.child_path(i)) for i, v in enumerate(self.value)]

    def has(self, key: str) -> bool:
        return isinstance(self.value, dict) and key in self.value

    def __getitem__(self, key: str) -> Node:
        self.mapping()
        if key not in self.value:
            raise Node(None, self.source, self.child_path(key)).error("missing required key")
        return Node(self.value[key], self.source, self.child_path(key))

    def get(self, key: str, default: Any = _MISSING) -> Node:
        self.mapping()
        if key not in self.value:
            return Node(default, self.source, self.child_path(key))
        return self[key]

    def number(self, *, minimum: float | None = None, positive: bool = False) -> float:
        v = self.value
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise self.error(f"expected a finite number, got {_kind(v)}")
        if positive and v <= 0:
            raise self.error(f"expected a number > 0, got {v}")
        if minimum is not None and v < minimum:
            raise self.error(f"expected a number >= {minimum}, got {v}")
        return float(v)

    def integer(self, *, minimum: int | None = None, maximum: int | None = None) -> int:
        v = self.value
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.error(f"expected an integer, got {_kind(v)}")
        if minimum is not None and v < minimum:
            raise self.error(f"expected an integer >= {minimum}, got {v}")
        if maximum is not None and v > maximum:
            raise self.error(f"expected an integer <= {maximum}, got {v}")
        return v

    def boolean(self) -> bool:
        if not isinstance(self.value, bool):
            raise self.error(f"expected true or false, got {_kind(self.value)}")
        return self.value

    def string(self, choices: list[str] | None = None) -> str:
        if not isinstance(self.value, str) or not self.value:
            raise self.error(f"expected a non-empty string, got {_kind(self.value)}")
        if choices is not None and self.value not in choices:
            raise self.error(f"expected one of {choices}, got {self.value!r}")
        return self.value

    def numbers(self, length: int | None = None) -> list[float]:
        items = self.list()
        if length is not None and len(items) != length:
            raise self.error(f"expected a list of {length} numbers, got {len(items)}")
        return [n.number() for n in items]


def _kind(value: Any) -> str:
    if value is None or value is _MISSING:
        return "nothing"
    if isinstance(value, bool):
        return f"boolean {value}"
    if isinstance(value, int | float):
        return f"number {value}"
    if isinstance(value, str):
        return f"string {value!r}"
    return type(value).__name__


def load_yaml(path: str | Path) -> Node:
    """Parse a YAML file into a root ``Node``; I/O and syntax errors become one line."""
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise FileFormatError(f"{source}: cannot read: {exc.strerror or exc}") from None
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark else "(parse)"
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise FileFormatError(f"{source}: {where}: {problem}") from None
    return Node(value, source)
