format: fisra-scenario/1
name: val-00046
description: 'generated: converging, adsb-only, conflict'
duration_s: 91.4
aircraft:
- id: uav1
  start:
    north_m: -821.5
    east_m: -281.58
    alt_m: 187.5
    airspeed_mps: 21.57
    heading_deg: 18.679
  target:
    north_m: 961.66
    east_m: 321.27
    alt_m: 187.5
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 707.71
    east_m: -728.13
    alt_m: 172.27
    airspeed_mps: 25.697
    heading_deg: 134.094
  target:
    north_m: -989.01
    east_m: 1023.12
    alt_m: 172.27
  sensors:
  - adsb
- id: uav3
  start:
    north_m: 6.2
    east_m: 854.76
    alt_m: 175.93
    airspeed_mps: 20.534
    heading_deg: 269.582
  target:
    north_m: -9.06
    east_m: -1235.11
    alt_m: 175.93
  sensors:
  - adsb
