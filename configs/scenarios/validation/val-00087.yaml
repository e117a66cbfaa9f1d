format: fisra-scenario/1
name: val-00087
description: 'generated: crossing, cooperative, conflict'
duration_s: 106.7
aircraft:
- id: uav1
  start:
    north_m: -214.55
    east_m: 1342.01
    alt_m: 121.24
    airspeed_mps: 29.509
    heading_deg: 279.083
  target:
    north_m: 168.79
    east_m: -1055.79
    alt_m: 121.24
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -956.42
    east_m: 822.49
    alt_m: 135.36
    airspeed_mps: 23.919
    heading_deg: 319.431
  target:
    north_m: 1444.03
    east_m: -1232.72
    alt_m: 135.36
  sensors:
  - radar
  - adsb
