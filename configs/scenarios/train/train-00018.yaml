format: fisra-scenario/1
name: train-00018
description: 'generated: head-on, cooperative, symmetric conflict'
duration_s: 109.6
aircraft:
- id: uav1
  start:
    north_m: -692.39
    east_m: -837.07
    alt_m: 120.44
    airspeed_mps: 18.558
    heading_deg: 50.404
  target:
    north_m: 680.98
    east_m: 823.27
    alt_m: 120.44
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 692.39
    east_m: 837.07
    alt_m: 120.44
    airspeed_mps: 18.558
    heading_deg: 230.404
  target:
    north_m: -680.98
    east_m: -823.27
    alt_m: 120.44
  sensors:
  - radar
  - adsb
