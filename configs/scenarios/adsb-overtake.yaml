format: fisra-scenario/1
name: adsb-overtake
description: 'A manned-like intruder at 50 m/s, broadcasting ADS-B and never avoiding, overtakes a 23 m/s UAV (radar + ADS-B In) from behind on its track, at its height: the UAV''s radar never sees it.'
duration_s: 150
aircraft:
- id: uav1
  start: {north_m: 0.0, east_m: 0.0, alt_m: 200, airspeed_mps: 23, heading_deg: 0}
  target: {north_m: 6000.0, east_m: 0.0, alt_m: 200}
  sensors: [radar, adsb]
- id: intruder
  start: {north_m: -1500.0, east_m: 5.0, alt_m: 200, airspeed_mps: 50, heading_deg: 0}
  target: {north_m: 12000.0, east_m: 5.0, alt_m: 200}
  avoidance: false
  adsb_out: true
  sensors: [radar]
  v_min_mps: 40
  v_max_mps: 65
  climb_max_mps: 5
