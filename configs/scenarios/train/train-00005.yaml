format: fisra-scenario/1
name: train-00005
description: 'generated: head-on, radar vs avoids, symmetric conflict'
duration_s: 95.5
aircraft:
- id: uav1
  start:
    north_m: 596.63
    east_m: -944.28
    alt_m: 226.4
    airspeed_mps: 26.718
    heading_deg: 122.286
  target:
    north_m: -729.12
    east_m: 1153.96
    alt_m: 226.4
  sensors:
  - radar
- id: uav2
  start:
    north_m: -596.63
    east_m: 944.28
    alt_m: 226.4
    airspeed_mps: 26.718
    heading_deg: 302.286
  target:
    north_m: 729.12
    east_m: -1153.96
    alt_m: 226.4
  sensors:
  - radar
  - adsb
  adsb_out: false
