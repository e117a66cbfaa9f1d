format: fisra-scenario/1
name: radar-late-overtaker
description: "test-01218 of the 5,000 set: a faster intruder from behind and to the right, first in the radar's view 155 m away, 1.6 s before the NMAC"
duration_s: 88.3
aircraft:
- id: uav1
  start:
    north_m: 784.73
    east_m: -159.86
    alt_m: 279.9
    airspeed_mps: 20.231
    heading_deg: 168.486
  target:
    north_m: -1232.17
    east_m: 251.01
    alt_m: 279.9
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 696.13
    east_m: -541.35
    alt_m: 268.56
    airspeed_mps: 26.56
    heading_deg: 143.239
  target:
    north_m: -960.37
    east_m: 696.11
    alt_m: 268.56
  sensors:
  - radar
  - adsb
  avoidance: false
