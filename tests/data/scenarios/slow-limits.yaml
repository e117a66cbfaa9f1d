# The autopilot's airspeed limit (28 m/s) is below what a companion configured for
# 35 m/s may ask for: some speed commands are DENIED.
format: fisra-scenario/1
name: slow-limits
duration_s: 90
aircraft:
  - id: uav1
    start: {north_m: 0, east_m: 0, alt_m: 200, airspeed_mps: 27, heading_deg: 0}
    target: {north_m: 4800, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
    v_max_mps: 28
  - id: uav2
    start: {north_m: 2400, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 180}
    target: {north_m: -2400, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
    avoidance: false
