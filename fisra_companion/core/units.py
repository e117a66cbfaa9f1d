"""Unit factors. SI inside the core; user units only at the edges.

Multiply a value in the named unit by the factor to get SI:
``dmod_m = 0.32 * NMI``.
"""

import math

FT = 0.3048  # [m]
NMI = 1852.0  # [m]
KNOT = NMI / 3600.0  # [m/s]
FPM = FT / 60.0  # [m/s]
G = 9.80665  # standard gravity [m/s^2]
DEG = math.pi / 180.0  # [rad]

# The near mid-air collision (NMAC) cylinder: 500 ft horizontally, 100 ft vertically.
NMAC_HORIZONTAL_M = 500 * FT  # 152.4 m
NMAC_VERTICAL_M = 100 * FT  # 30.48 m
