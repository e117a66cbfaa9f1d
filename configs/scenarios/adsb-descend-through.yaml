format: fisra-scenario/1
name: adsb-descend-through
description: 'An intruder that broadcasts ADS-B and never avoids descends through a UAV''s level (radar + ADS-B In) while crossing at 90 deg.'
duration_s: 150
aircraft:
- id: uav1
  start: {north_m: 0.0, east_m: 0.0, alt_m: 300, airspeed_mps: 25, heading_deg: 0}
  target: {north_m: 4000.0, east_m: 0.0, alt_m: 300}
  sensors: [radar, adsb]
- id: intruder
  start: {north_m: 2000.0, east_m: -2000.0, alt_m: 420, airspeed_mps: 25, heading_deg: 90}
  target: {north_m: 2000.0, east_m: 2000.0, alt_m: 180}
  climb_max_mps: 1.5
  avoidance: false
  adsb_out: true
  sensors: [radar]
