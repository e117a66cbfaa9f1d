format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: manual.yaml
  seed: 1
  generations: 30
  selected_generation: 30
  ga:
    library: deap 1.4
    population: 24
    generations: 30
    cxpb: 0.6
    mutpb: 0.5
    indpb: 0.08
    sigma_frac: 0.06
    tournament: 3
    elite: 2
    fitness: normalised
    validate_every: 5
    seed_output: w_h
  fitness: {name: normalised, start: 3.076902, best: 1.242698}
  training_scenarios: {count: 40, sha256: 566b8a80c2d1009058a94d5798e81f2e37131ae6064be9867777ee7a5fd683b2}
  validation:
    generation: 30
    encounters: 100
    nmac: 6
    nmac_without: 100
    risk_ratio: 0.06
    induced_nmac: 0
    collisions: 8
    median_extra_path_pct: 3.6925668182715725
    fitness: 2.2065038624996207
  command: fisra train --scenarios configs/scenarios/train --validation configs/scenarios/validation --seed 1 --generations
    30 --population 24 --workers 2 --out configs/fis/trained.yaml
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
      params: [-203.5699980457177, -129.9309932676053, -60, 21.437940406961527]
    - name: Ahead
      type: triangle
      params: [-62.69184423963438, 0, 64.71856800850908]
    - name: Right
      type: trapezoid
      params: [0, 92.30245182720938, 149.3559861067356, 192.5119923750356]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-225.95536913551427, -180, -90, -7.850729121315216]
    - name: Zero
      type: triangle
      params: [-90, 1.5950298320297394, 90]
    - name: Positive
      type: trapezoid
      params: [1.67651156328446, 89.86880572350015, 125.75549180727009, 180]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0286262999356468, -1, -0.5259100071036177, -0.031034697844847865]
    - name: Zero
      type: triangle
      params: [-0.4729287794982355, 0, 0.48093272157579625]
    - name: Right
      type: trapezoid
      params: [0, 0.4405365676900985, 1.1323972047857642, 1.1927602527792278]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Positive}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Ahead, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Ahead, rel_heading_deg: Positive}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Right, rel_heading_deg: Negative}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Right, rel_heading_deg: Zero}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Positive}
    then: {a_geom_sense: Zero}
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
      params: [-90, -20.457718732119982, 90]
    - name: Positive
      type: trapezoid
      params: [-24.901292400205964, 98.68882566945884, 180, 180]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-98.07483160166248, 0, 300, 600]
    - name: Medium
      type: triangle
      params: [302.8060692278727, 600, 900]
    - name: High
      type: trapezoid
      params: [437.66499960385454, 900, 1182.995186793435, 1199.6379311305866]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.08304099629486619, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.1311552924626057, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.8006910409880356, 1, 1.0594230762320112]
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
    then: {a_threat: High}
  - if: {rel_heading_deg: Positive, d_h_m: Low}
    then: {a_threat: High}
  - if: {rel_heading_deg: Positive, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Positive, d_h_m: High}
    then: {a_threat: High}
- name: A5
  description: geometry decides the sense; with none, turn the way the target lies
  inputs:
  - name: a_geom_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -0.904029923075139, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 0.9456725402635523, 1]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -90, 0]
    - name: Zero
      type: triangle
      params: [-52.74728156519916, 17.62302859171265, 134.80962922002715]
    - name: Positive
      type: trapezoid
      params: [-30.447036296322167, 90, 180, 180]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -0.9727288125740354, -0.27719845289235534, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1.0721130055513317, 1.1173955377650697]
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
    then: {a_sense: Right}
  - if: {a_geom_sense: Zero, desired_turn_deg: Positive}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Negative}
    then: {a_sense: Zero}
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
      params: [-1, -0.9973549861153541, -0.5, 0.11460803466895284]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.31653770381231483]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 0.9995657886717861, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-126.44306512311618, 49.153039677408245, 300, 600]
    - name: Medium
      type: triangle
      params: [300, 695.17570286237, 900]
    - name: High
      type: trapezoid
      params: [600, 900, 1179.6323944594774, 1200]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90, -78.95808247356456, -45, -10.915640980147616]
    - name: Zero
      type: triangle
      params: [-42.11309144318287, 2.8836957891743253, 62.05686160032813]
    - name: Right
      type: trapezoid
      params: [5.236057616624832, 49.576587963854024, 90, 90]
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
      params: [0, 0.051141593627552176, 0.18555660256347378, 0.49903902613441564]
    - name: Medium
      type: triangle
      params: [0.358690353373828, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.7904571956443949, 0.9704683368443128, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -60, -11.32395268797013, 5.792262067463231]
    - name: Zero
      type: triangle
      params: [-20, -7.114172091425496, 24.067152302643485]
    - name: Positive
      type: trapezoid
      params: [0, 20, 60, 60.01827027852679]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-11.479966364267144, -10, -2.865800643588915, 0]
    - name: Zero
      type: triangle
      params: [-4.532384632190625, -0.9766310272834599, 6.472517869057116]
    - name: Increase
      type: trapezoid
      params: [0, 3.422294804307133, 10, 11.177029606940895]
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
      params: [-322.44592060019386, -219.73896973797895, -60, 0]
    - name: Level
      type: triangle
      params: [-60, 0, 43.248324862223114]
    - name: Below
      type: trapezoid
      params: [-1.4253676083948539, 60, 296.8246954739879, 304.19049320078113]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-207.58665883612102, -182.5436380836132, -39.91612376137208, 0]
    - name: Zero
      type: triangle
      params: [-50, 0, 55.95943847261467]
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
      params: [-1, -1, -0.5, 0.12606770807980194]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.35293435854424815]
    - name: Climb
      type: trapezoid
      params: [0, 0.5528577318751658, 0.9820726251916782, 1]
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
    then: {b_sense: Descend}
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
      params: [82.14135723203053, 150, 213.84198713733957]
    - name: High
      type: trapezoid
      params: [150, 225, 300, 303.30274640773763]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -3, 0]
    - name: Zero
      type: triangle
      params: [-3, 0.10586153113880668, 3]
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
      params: [-0.07101637492050762, 0.03693438478765674, 0.25, 0.45795013249054595]
    - name: Medium
      type: triangle
      params: [0.20829560588353252, 0.47140389249029035, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.7431080160532839, 1, 1.01601974915139]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {b_threat: Low}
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
      params: [-1, -0.9897926620634793, -0.5, -0.08321607812304395]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Climb
      type: trapezoid
      params: [-0.014812877313187716, 0.5, 1, 1]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.2283749473977937, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.7302886192087168]
    - name: High
      type: trapezoid
      params: [0.5867214117655014, 0.75, 1, 1]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-171.65315961899782, -150, -91.80111785245847, 0]
    - name: Zero
      type: triangle
      params: [-75, 0, 79.93441970401366]
    - name: Up
      type: trapezoid
      params: [0, 75, 144.95843331269845, 165.5096679314074]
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
    then: {dh_ca_m: Down}
- name: B4
  description: slow the vertical closure when threatening
  inputs:
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.040722047831900796, 0, 0.25, 0.4966556688857395]
    - name: Medium
      type: triangle
      params: [0.21067991459015234, 0.5377881461626196, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1.0818981190496295]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.048284964440995, -10.116626127884428, -2.2782957564478825, 0]
    - name: Zero
      type: triangle
      params: [-0.6496043388803647, 0, 3]
    - name: Positive
      type: trapezoid
      params: [0, 3.456658254025984, 10, 11.92485936427238]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-5, -4.297733085319323, -2.5, 0]
    - name: Zero
      type: triangle
      params: [-2.5, -0.31647473084647715, 2.5]
    - name: Increase
      type: trapezoid
      params: [-0.45986381975088886, 3.148705788275177, 4.7525525307944285, 4.8223557019014605]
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
    then: {dvz_ca_mps: Decrease}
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
      params: [0, 28.577107793663046, 300, 600]
    - name: Medium
      type: triangle
      params: [270.1876781446157, 624.3714750284803, 873.9263464193275]
    - name: High
      type: trapezoid
      params: [600, 887.6646526702655, 1230.3740825614436, 1363.1036872128639]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60.81811698206148, -58.80669302207111, -19.689577730279176, 5.192962682243993]
    - name: Zero
      type: triangle
      params: [-20, 0, 20]
    - name: Positive
      type: trapezoid
      params: [2.265315710430527, 16.288410993112354, 49.09624674722155, 72.4784848608013]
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
      params: [0.5, 0.5595359274698828, 1, 1.0346261490335507]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_h_m: Low, v_x_mps: Negative}
    then: {c_h_urgency: Low}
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
      params: [0, 6.605819241344017, 75, 150]
    - name: Medium
      type: triangle
      params: [75, 178.63967159018057, 225]
    - name: High
      type: trapezoid
      params: [160.40187319297823, 225, 297.74953452717375, 306.5117575182735]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -3, 0]
    - name: Zero
      type: triangle
      params: [-4.4078946253686695, 0, 2.397948589675913]
    - name: Positive
      type: trapezoid
      params: [-0.023056720965680445, 3.710854296859152, 10, 10]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.025819817114838866, 0, 0.31689697455595645, 0.47092860833414363]
    - name: Medium
      type: triangle
      params: [0.4021613205023119, 0.5, 0.72246228278337]
    - name: High
      type: trapezoid
      params: [0.5154064780883215, 0.75, 0.9449990992242704, 1]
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
      params: [0, 0, 0.22896496391936874, 0.48312431626202573]
    - name: Medium
      type: triangle
      params: [0.3360437206638319, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.7772724474201341, 0.9921778223955774, 0.9921778223955774]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.02836926573258133, 0.25, 0.4811787037195931]
    - name: Medium
      type: triangle
      params: [0.25, 0.46993885324234885, 0.7841391567933973]
    - name: High
      type: trapezoid
      params: [0.5237955374584777, 0.75, 1, 1.032684766284151]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.11075898944303272, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25775347739336185, 0.5192746420913479, 0.7388543553784314]
    - name: High
      type: trapezoid
      params: [0.4859528341186012, 0.75, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Medium}
