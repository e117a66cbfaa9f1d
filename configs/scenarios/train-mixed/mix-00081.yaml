format: fisra-scenario/1
name: mix-00081
description: 'generated: crossing, adsb vs avoids, conflict'
duration_s: 91.3
aircraft:
- id: uav1
  start:
    north_m: 1018.37
    east_m: -497.63
    alt_m: 140.19
    airspeed_mps: 28.848
    heading_deg: 153.957
  target:
    north_m: -1356.79
    east_m: 663.0
    alt_m: 140.19
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 411.81
    east_m: -922.84
    alt_m: 146.62
    airspeed_mps: 26.49
    heading_deg: 115.582
  target:
    north_m: -842.44
    east_m: 1697.11
    alt_m: 146.62
  sensors:
  - adsb
  adsb_out: false
