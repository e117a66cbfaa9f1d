# expect: bad-lat.yaml: origin.lat_deg: expected a latitude in [-90, 90], got 95.0
format: fisra-scenario/1
name: bad
duration_s: 10
aircraft:
  - id: a
    start: {north_m: 0, east_m: 0, alt_m: 100, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 1000, east_m: 0, alt_m: 100}
origin: {lat_deg: 95, lon_deg: 0}
