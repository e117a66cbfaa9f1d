# expect: wind-unknown-key.yaml: wind.gust_mps: unknown key
format: fisra-scenario/1
name: bad
duration_s: 10
aircraft:
  - id: a
    start: {north_m: 0, east_m: 0, alt_m: 100, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 1000, east_m: 0, alt_m: 100}
wind: {speed_mps: 3, from_deg: 270, gust_mps: 4}
