"""The resolution's state, what makes the decision a controller: when each
ownship avoids, clear-of-conflict hysteresis, the held escape sense, and the
first-order filter between the raw resolution and the command flown."""

from __future__ import annotations

import copy

import numpy as np

from fisra_companion.core.angles import wrap_pi
from fisra_companion.core.dynamics import COMMAND_FIELDS, Command, Limits


class ResolutionState:
    """Per-ownship state of N ownships. Times in seconds, headings in radians."""

    def __init__(self, n: int, decision_period_s: float, clear_s: float, smoothing_s: float,
                 min_alt_m: float):  # fmt: skip
        self.dt_s, self.clear_s, self.smoothing_s = decision_period_s, clear_s, smoothing_s
        self.min_alt_m = min_alt_m
        self.avoiding = np.zeros(n, bool)
        self.clear_timer = np.full(n, np.inf)  # since the last threat [s]; inf: none yet
        # The vertical escape: +1 climb, -1 descend, chosen at onset and held; 0 not escaping.
        self.escape_sense = np.zeros(n)
        # ... 1 where it keeps the FIS's turn and speed: once kept, held until clear.
        self.escape_turn = np.zeros(n)
        # The urgent escape's turn (+1 right, -1 left, 0 none) and heading [rad], held.
        self.urgent_turn = np.zeros(n)
        self.urgent_heading = np.zeros(n)
        # 1 once an RA was answered in this avoidance: collision avoidance holds it.
        self.collision = np.zeros(n)
        # Each layer's requests of the last cycles, one bit each (newest lowest): a
        # resolution starts on M of N (``onset``).
        self.ra_requests = np.zeros(n, np.int64)
        self.wc_requests = np.zeros(n, np.int64)
        self.filtered = Command(np.zeros(n), np.zeros(n), np.zeros(n))

    # The per-ownship arrays, (N,) each; the rest are the parameters.
    ROWS = (
        "avoiding",
        "clear_timer",
        "escape_sense",
        "escape_turn",
        "urgent_turn",
        "urgent_heading",
        "collision",
        "ra_requests",
        "wc_requests",
    )

    def rows(self) -> list[np.ndarray]:
        """Every per-ownship array, the filtered command's included."""
        return [
            *(getattr(self, f) for f in self.ROWS),
            *(getattr(self.filtered, f) for f in COMMAND_FIELDS),
        ]

    def decider(self) -> np.ndarray:
        """(N,) int8: what sets each ownship's command (``config.DECIDERS``, 1-based;
        0 not avoiding), from the escapes it holds. Through the clear-of-conflict wait
        it is what set the command held."""
        code = np.where(self.urgent_turn != 0, 4,
                        np.where(self.escape_sense != 0, np.where(self.escape_turn > 0, 2, 3), 1))  # fmt: skip
        return np.where(self.avoiding, code, 0).astype(np.int8)

    def layer(self) -> np.ndarray:
        """(N,) int8: what each ownship avoids for (``config.LAYERS``, 1-based; 0 not
        avoiding): collision avoidance from its first RA until clear, else well clear."""
        return np.where(self.avoiding, np.where(self.collision > 0, 2, 1), 0).astype(np.int8)

    def take(self, index: np.ndarray) -> ResolutionState:
        """The state of the ownships at ``index``, a copy: row k is row ``index[k]``."""
        out = copy.copy(self)
        for f in self.ROWS:
            setattr(out, f, getattr(self, f)[index])
        out.filtered = Command(*(getattr(self.filtered, f)[index] for f in COMMAND_FIELDS))
        return out

    def onset(self, layer: str, wanted: np.ndarray, m, n: int) -> np.ndarray:
        """(N,) bool: where ``layer`` (``ra``, ``wc``) resolves this cycle, of ``wanted``
        (N,), where it asks to: while avoiding at once, else once asked in ``m`` (an int,
        or (N,)) of the last ``n`` cycles, this one included (DAIDALUS's M-of-N alerting)."""
        name = f"{layer}_requests"
        requests = ((getattr(self, name) << 1) | wanted) & ((1 << n) - 1)
        setattr(self, name, requests)
        asked = sum((requests >> b) & 1 for b in range(n))
        return wanted & (self.avoiding | (asked >= m))

    def since_clear(self) -> np.ndarray:
        """(N,) seconds since the last clear of conflict (inf: none; 0 while avoiding)."""
        return np.where(self.avoiding, 0.0, self.clear_timer - self.clear_s)

    def step(self, threatened: np.ndarray, raw: Command, desired: Command, limits: Limits,
             collision: np.ndarray) -> Command:  # fmt: skip
        """Advance one decision period with ``threatened`` (N,) and the raw
        resolution ``raw``; the command to fly, (N,): the filtered resolution while
        avoiding (never below ``min_alt_m``), else ``desired``; airspeed within limits.
        ``collision`` (N,): where the threat is an RA's."""
        onset = threatened & ~self.avoiding
        self.clear_timer = np.where(threatened, 0.0, self.clear_timer + self.dt_s)
        self.avoiding = (self.avoiding | threatened) & (self.clear_timer < self.clear_s)
        self.collision = np.where(self.avoiding, np.maximum(self.collision, collision), 0.0)
        self.escape_sense = np.where(self.avoiding, self.escape_sense, 0.0)
        self.escape_turn = np.where(self.avoiding, self.escape_turn, 0.0)
        urgent = self.urgent_turn != 0  # full performance: no smoothing
        self.urgent_turn = np.where(self.avoiding, self.urgent_turn, 0.0)
        # Smooth the command; on onset the filter starts from the follower's command.
        a = np.where(urgent, 1.0, self.dt_s / (self.smoothing_s + self.dt_s))
        start = lambda f, d: np.where(onset, d, f)  # noqa: E731
        f_psi, f_h, f_v = (
            start(getattr(self.filtered, n), getattr(desired, n)) for n in COMMAND_FIELDS
        )
        active = threatened  # between threats (clearing) the last command is held
        self.filtered = Command(
            psi_c=np.where(active, wrap_pi(f_psi + a * wrap_pi(raw.psi_c - f_psi)), f_psi),
            h_c=np.where(active, f_h + a * (raw.h_c - f_h), f_h),
            va_c=np.where(active, f_v + a * (raw.va_c - f_v), f_v),
        )
        return Command(
            psi_c=np.where(self.avoiding, self.filtered.psi_c, desired.psi_c),
            h_c=np.where(self.avoiding, np.maximum(self.filtered.h_c, self.min_alt_m), desired.h_c),
            va_c=np.clip(
                np.where(self.avoiding, self.filtered.va_c, desired.va_c),
                limits.v_min_mps,
                limits.v_max_mps,
            ),
        )
