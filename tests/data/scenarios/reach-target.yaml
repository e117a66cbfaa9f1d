# Head-on, then both must be back on their mission and reach their targets.
format: fisra-scenario/1
name: reach-target
duration_s: 200
aircraft:
  - id: uav1
    start: {north_m: 0, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 2600, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
  - id: uav2
    start: {north_m: 2000, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 180}
    target: {north_m: -600, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
