format: fisra-scenario/1
name: adsb-only-head-on
description: 'adsb-head-on with a UAV that has ADS-B In only (no radar): the SITL streams no OBSTACLE_DISTANCE_3D to it.'
duration_s: 120
aircraft:
- id: uav1
  start: {north_m: 0.0, east_m: 0.0, alt_m: 100, airspeed_mps: 23, heading_deg: 0}
  target: {north_m: 4000.0, east_m: 0.0, alt_m: 100}
  sensors: [adsb]
- id: intruder
  start: {north_m: 1500.0, east_m: 10.0, alt_m: 100, airspeed_mps: 25, heading_deg: 180}
  target: {north_m: -2500.0, east_m: 10.0, alt_m: 100}
  avoidance: false
  adsb_out: true
  sensors: [radar]
