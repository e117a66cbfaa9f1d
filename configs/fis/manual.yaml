format: fisra-fis/1
name: paper-manual
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance: {kind: manual, source: fisra_companion.fis.paper.manual_model}
inputs_outside_universe: clamp
inputs:
- {name: bearing_deg, unit: deg, description: 'psi_oi: bearing of the intruder from the ownship nose, (-180, 180], right positive'}
- {name: rel_heading_deg, unit: deg, description: 'psi_i/o = psi_i - psi_o, wrapped to (-180, 180]'}
- {name: desired_turn_deg, unit: deg, description: 'psi^d - psi: the turn the target follower wants, (-180, 180]'}
- {name: d_h_m, unit: m, description: 'd_h: horizontal distance to the intruder (eq. 24)'}
- {name: v_x_mps, unit: m/s, description: 'V_x: horizontal closure rate, positive closing (eq. 27)'}
- {name: dh_target_m, unit: m, description: 'Delta h_T: target height above the ownship (eq. 17)'}
- {name: d_v_m, unit: m, description: 'd_v = p_di - p_do: intruder below positive (eq. 25)'}
- {name: abs_d_v_m, unit: m, description: '|d_v|: vertical separation'}
- {name: v_z_mps, unit: m/s, description: 'V_z: vertical closure rate, positive closing'}
outputs: [dpsi_ca_deg, dvx_ca_mps, dh_ca_m, dvz_ca_mps, w_h]
systems:
- name: A1
  description: turn away from the intruder's side; head-on (rel. heading 180) breaks left
  inputs:
  - name: bearing_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Left
      type: trapezoid
      params: [-180, -180, -60, 0]
    - name: Ahead
      type: triangle
      params: [-60, 0, 60]
    - name: Right
      type: trapezoid
      params: [0, 60, 180, 180]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -90, 0]
    - name: Zero
      type: triangle
      params: [-90, 0, 90]
    - name: Positive
      type: trapezoid
      params: [0, 90, 180, 180]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Positive}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Ahead, rel_heading_deg: Positive}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Negative}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Zero}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Positive}
    then: {a_geom_sense: Left}
- name: A2
  description: 'the paper''s Table 1: horizontal threat from relative heading and distance'
  inputs:
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -90, 0]
    - name: Zero
      type: triangle
      params: [-90, 0, 90]
    - name: Positive
      type: trapezoid
      params: [0, 90, 180, 180]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 300, 600]
    - name: Medium
      type: triangle
      params: [300, 600, 900]
    - name: High
      type: trapezoid
      params: [600, 900, 1200, 1200]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: High}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Negative, d_h_m: High}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Zero, d_h_m: High}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Positive, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Positive, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Positive, d_h_m: High}
    then: {a_threat: Low}
- name: A5
  description: geometry decides the sense; with none, turn the way the target lies
  inputs:
  - name: a_geom_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1, 1]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -90, 0]
    - name: Zero
      type: triangle
      params: [-90, 0, 90]
    - name: Positive
      type: trapezoid
      params: [0, 90, 180, 180]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Left}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Zero, desired_turn_deg: Zero}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Positive}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Negative}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Positive}
    then: {a_sense: Right}
- name: A3
  description: 'heading change: the sense, larger when close'
  inputs:
  - name: a_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 300, 600]
    - name: Medium
      type: triangle
      params: [300, 600, 900]
    - name: High
      type: trapezoid
      params: [600, 900, 1200, 1200]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90, -90, -45, 0]
    - name: Zero
      type: triangle
      params: [-45, 0, 45]
    - name: Right
      type: trapezoid
      params: [0, 45, 90, 90]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: Medium}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: High}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: Medium}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Medium}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: High}
    then: {dpsi_ca_deg: Zero}
- name: A4
  description: slow the closure when the threat is high and closing
  inputs:
  - name: a_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -60, -20, 0]
    - name: Zero
      type: triangle
      params: [-20, 0, 20]
    - name: Positive
      type: trapezoid
      params: [0, 20, 60, 60]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-10, -10, -5, 0]
    - name: Zero
      type: triangle
      params: [-5, 0, 5]
    - name: Increase
      type: trapezoid
      params: [0, 5, 10, 10]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_threat: Low, v_x_mps: Negative}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Low, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Low, v_x_mps: Positive}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Negative}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Negative}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: High, v_x_mps: Zero}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
- name: B1
  description: move away vertically; co-altitude follows the target's side
  inputs:
  - name: d_v_m
    universe: [-300, 300]
    unit: m
    terms:
    - name: Above
      type: trapezoid
      params: [-300, -300, -60, 0]
    - name: Level
      type: triangle
      params: [-60, 0, 60]
    - name: Below
      type: trapezoid
      params: [0, 60, 300, 300]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-200, -200, -50, 0]
    - name: Zero
      type: triangle
      params: [-50, 0, 50]
    - name: Positive
      type: trapezoid
      params: [0, 50, 200, 200]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Climb
      type: trapezoid
      params: [0, 0.5, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Zero}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Positive}
    then: {b_sense: Descend}
  - if: {d_v_m: Level, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Level, dh_target_m: Zero}
    then: {b_sense: Zero}
  - if: {d_v_m: Level, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Negative}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Positive}
    then: {b_sense: Climb}
- name: B2
  description: vertical threat from separation and vertical closure
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 75, 150]
    - name: Medium
      type: triangle
      params: [75, 150, 225]
    - name: High
      type: trapezoid
      params: [150, 225, 300, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -3, 0]
    - name: Zero
      type: triangle
      params: [-3, 0, 3]
    - name: Positive
      type: trapezoid
      params: [0, 3, 10, 10]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {b_threat: High}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {b_threat: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {b_threat: Low}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {b_threat: Low}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {b_threat: Medium}
- name: B3
  description: 'altitude change: the sense, scaled by the threat'
  inputs:
  - name: b_sense
    universe: [-1, 1]
    terms:
    - name: Descend
      type: trapezoid
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Climb
      type: trapezoid
      params: [0, 0.5, 1, 1]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-150, -150, -75, 0]
    - name: Zero
      type: triangle
      params: [-75, 0, 75]
    - name: Up
      type: trapezoid
      params: [0, 75, 150, 150]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Down}
  - if: {b_sense: Zero, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Climb, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Climb, b_threat: Medium}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: High}
    then: {dh_ca_m: Up}
- name: B4
  description: slow the vertical closure when threatening
  inputs:
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -3, 0]
    - name: Zero
      type: triangle
      params: [-3, 0, 3]
    - name: Positive
      type: trapezoid
      params: [0, 3, 10, 10]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-5, -5, -2.5, 0]
    - name: Zero
      type: triangle
      params: [-2.5, 0, 2.5]
    - name: Increase
      type: trapezoid
      params: [0, 2.5, 5, 5]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Positive}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: High, v_z_mps: Zero}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
- name: C1
  description: 'horizontal urgency: close and closing'
  inputs:
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 300, 600]
    - name: Medium
      type: triangle
      params: [300, 600, 900]
    - name: High
      type: trapezoid
      params: [600, 900, 1200, 1200]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -60, -20, 0]
    - name: Zero
      type: triangle
      params: [-20, 0, 20]
    - name: Positive
      type: trapezoid
      params: [0, 20, 60, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_h_m: Low, v_x_mps: Negative}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Low, v_x_mps: Zero}
    then: {c_h_urgency: High}
  - if: {d_h_m: Low, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: Medium, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Zero}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: High, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: High, v_x_mps: Zero}
    then: {c_h_urgency: Low}
  - if: {d_h_m: High, v_x_mps: Positive}
    then: {c_h_urgency: Medium}
- name: C2
  description: 'vertical dominance: already apart vertically and not closing'
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 75, 150]
    - name: Medium
      type: triangle
      params: [75, 150, 225]
    - name: High
      type: trapezoid
      params: [150, 225, 300, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -3, 0]
    - name: Zero
      type: triangle
      params: [-3, 0, 3]
    - name: Positive
      type: trapezoid
      params: [0, 3, 10, 10]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {c_v_dominance: Medium}
- name: C3
  description: W_h, the horizontal weight; W_v = 1 - W_h
  inputs:
  - name: c_h_urgency
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Medium}
