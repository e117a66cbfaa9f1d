"""Detection thresholds (SPEC §5): a frozen dataclass with unit-suffixed fields."""

from __future__ import annotations

from dataclasses import dataclass

from fisra_companion.units import FT, NMI


@dataclass(frozen=True)
class Thresholds:
    """TCAS-style alerting thresholds.

    The paper's defaults are TCAS II sensitivity level 4 TA values x 2/3:
    tau 20 s, DMOD 0.32 nmi (593 m), ZTHR 570 ft (174 m).
    """

    name: str = "paper"
    tau_s: float = 20.0  # range and vertical tau threshold [s]
    dmod_m: float = 0.32 * NMI  # horizontal distance threshold [m]
    zthr_m: float = 570 * FT  # vertical distance threshold [m]
    collision_factor: float = 0.3  # collision volume as a fraction of DMOD / ZTHR

    @property
    def collision_horizontal_m(self) -> float:
        return self.collision_factor * self.dmod_m

    @property
    def collision_vertical_m(self) -> float:
        return self.collision_factor * self.zthr_m


PAPER = Thresholds()
