format: fisra-scenario/1
name: val-00005
description: 'generated: head-on, cooperative, conflict'
duration_s: 105.7
aircraft:
- id: uav1
  start:
    north_m: -974.01
    east_m: 344.66
    alt_m: 137.66
    airspeed_mps: 18.588
    heading_deg: 340.513
  target:
    north_m: 1287.79
    east_m: -455.7
    alt_m: 137.66
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1065.17
    east_m: -460.17
    alt_m: 161.75
    airspeed_mps: 22.675
    heading_deg: 156.975
  target:
    north_m: -1404.61
    east_m: 589.45
    alt_m: 161.75
  sensors:
  - radar
  - adsb
