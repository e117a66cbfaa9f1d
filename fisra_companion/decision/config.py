"""The decision's parameters and its per-cycle output."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fisra_companion.core.dynamics import COMMAND_FIELDS, Command
from fisra_companion.core.sensing import AdsbConfig, RadarConfig
from fisra_companion.core.wellclear import WellClear

ESCAPES = ("vertical", "none")
# What the FIS's heading and height changes are added to (``AvoidanceConfig.fis_reference``).
FIS_REFERENCES = ("desired", "state")


@dataclass(frozen=True)
class AvoidanceConfig:
    """Decision parameters. Times in seconds, distances in metres."""

    thresholds: str = "paper"  # a name of fisra_companion.core.detection.DETECTORS
    decision_period_s: float = 0.1  # 10 Hz decision cycle
    clear_s: float = 3.0  # RA-free time before clear of conflict (hysteresis)
    smoothing_s: float = 1.0  # first-order time constant of the command filter
    min_alt_m: float = 30.0  # never command below this height
    # A track not updated for this long is forgotten; until then it is extrapolated
    # (the service's traffic table, and the simulated sensors, alike).
    track_timeout_s: float = 5.0
    multi_threat: str = "best-miss"  # best-miss | nearest
    escape: str = "vertical"  # vertical | none: the FIS's vertical escape (decision.escape)
    logic: str = (
        "fis"  # fis | vertical | perpendicular | geometric (fisra_companion.core.baselines)
    )
    radar: RadarConfig = field(default_factory=RadarConfig)
    adsb: AdsbConfig = field(default_factory=AdsbConfig)
    # The well-clear layer in front of the RA (core.wellclear), for ``logic: fis``.
    well_clear: WellClear = field(default_factory=WellClear)
    # Both layers fly the FIS's own command wherever it is predicted to resolve, and
    # an escape only until it is again (decision.escape, ``give_back``; issue 36).
    fis_first: bool = True
    # The FIS's heading and height changes (eq. 32-33) are offsets from the desired
    # command (``desired``), or from the current heading and height (``state``, the
    # paper's equations as printed: a held output turns and climbs without end).
    fis_reference: str = "desired"
    # Within ``avoidance.REALERT_S`` of a clear of conflict an RA starts once detected
    # in M of the last N cycles (the well clear's own onset: ``WellClear.onset_m``), for
    # the FIS with its escape; the paper's logic and the baselines start on the first.
    ra_onset_m: int = 2
    ra_onset_n: int = 2

    def __post_init__(self):
        # Anything but "desired" would otherwise fly the paper's reference unnoticed.
        if self.fis_reference not in FIS_REFERENCES:
            raise ValueError(f"fis_reference: expected one of {list(FIS_REFERENCES)}, "
                             f"got {self.fis_reference!r}")  # fmt: skip


# What set the command of an ownship that avoids (``Decision.decider``, 1-based; 0 is
# not avoiding; docs/avoidance.md):
DECIDERS = (
    "own",  # the logic's own command: the FIS's (or the baseline's)
    "turn+escape",  # the FIS's turn and speed with the vertical escape's climb or descent
    "escape",  # the vertical escape, on the desired course and speed
    "urgent",  # the urgent escape: full climb or descent with a 90-degree turn
)


# Which layer an ownship that avoids answers (``Decision.layer``, 1-based; 0 none):
LAYERS = ("well-clear", "collision")  # the corrective well-clear alert's; the RA's


@dataclass
class Decision:
    command: Command  # what to fly, (N,)
    avoiding: np.ndarray  # (N,) bool
    level: np.ndarray  # (N, K) alert level per intruder (core.detection: TA, RA)
    threat: np.ndarray  # (N,) index of the threat whose command is flown, -1 none
    decider: np.ndarray  # (N,) int8: 1 + the DECIDERS index of what set the command, 0 none
    well_clear: np.ndarray  # (N, K) int8 well-clear alert level (core.wellclear)
    layer: np.ndarray  # (N,) int8: 1 + the LAYERS index of what it avoids for, 0 none

    def take(self, index: np.ndarray) -> Decision:
        """The decision of the ownships at ``index``: row k is row ``index[k]``."""
        cmd = Command(*(getattr(self.command, f)[index] for f in COMMAND_FIELDS))
        return Decision(cmd, self.avoiding[index], self.level[index], self.threat[index],
                        self.decider[index], self.well_clear[index], self.layer[index])  # fmt: skip
