format: fisra-scenario/1
name: train-00024
description: 'generated: crossing, adsb-only, conflict'
duration_s: 101.2
aircraft:
- id: uav1
  start:
    north_m: -492.0
    east_m: 1010.96
    alt_m: 164.6
    airspeed_mps: 22.814
    heading_deg: 295.95
  target:
    north_m: 863.87
    east_m: -1775.09
    alt_m: 164.6
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -974.1
    east_m: -529.27
    alt_m: 150.44
    airspeed_mps: 22.212
    heading_deg: 31.794
  target:
    north_m: 912.61
    east_m: 640.25
    alt_m: 150.44
  sensors:
  - adsb
