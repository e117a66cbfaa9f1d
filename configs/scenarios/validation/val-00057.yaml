format: fisra-scenario/1
name: val-00057
description: 'generated: converging, adsb-only, conflict'
duration_s: 96.8
aircraft:
- id: uav1
  start:
    north_m: 167.16
    east_m: 924.07
    alt_m: 263.08
    airspeed_mps: 20.659
    heading_deg: 259.115
  target:
    north_m: -230.04
    east_m: -1141.55
    alt_m: 263.08
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1010.46
    east_m: -338.65
    alt_m: 259.79
    airspeed_mps: 22.761
    heading_deg: 18.958
  target:
    north_m: 1819.46
    east_m: 633.45
    alt_m: 259.79
  sensors:
  - adsb
- id: uav3
  start:
    north_m: 783.75
    east_m: -659.16
    alt_m: 277.21
    airspeed_mps: 23.33
    heading_deg: 139.79
  target:
    north_m: -969.23
    east_m: 822.77
    alt_m: 277.21
  sensors:
  - adsb
