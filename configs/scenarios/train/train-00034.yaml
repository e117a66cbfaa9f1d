format: fisra-scenario/1
name: train-00034
description: 'generated: converging, cooperative, conflict'
duration_s: 98.1
aircraft:
- id: uav1
  start:
    north_m: -886.36
    east_m: 437.97
    alt_m: 219.73
    airspeed_mps: 20.794
    heading_deg: 333.719
  target:
    north_m: 1547.24
    east_m: -763.8
    alt_m: 219.73
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -434.88
    east_m: -977.08
    alt_m: 202.61
    airspeed_mps: 24.508
    heading_deg: 66.013
  target:
    north_m: 563.11
    east_m: 1265.81
    alt_m: 202.61
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 1284.5
    east_m: -324.25
    alt_m: 210.78
    airspeed_mps: 29.772
    heading_deg: 164.775
  target:
    north_m: -1661.36
    east_m: 477.51
    alt_m: 210.78
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 361.79
    east_m: 1246.84
    alt_m: 199.98
    airspeed_mps: 29.84
    heading_deg: 253.956
  target:
    north_m: -374.85
    east_m: -1314.71
    alt_m: 199.98
  sensors:
  - radar
  - adsb
