format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: manual.yaml
  seed: 1
  generations: 30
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
  fitness: {name: normalised, start: 4.877527, best: 2.934576}
  training_scenarios: {count: 40, sha256: 8fbd74634ffe3ff2e2add4b4bbd2910e3292133984c80d56a32336319bae4340}
  validation:
    generation: 30
    encounters: 100
    nmac: 14
    nmac_without: 100
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 15
    median_extra_path_pct: 7.631481039045357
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
      params: [-180, -180, -60, 25.15576958460069]
    - name: Ahead
      type: triangle
      params: [-79.82261659316725, -37.82622312297021, 61.2845280369036]
    - name: Right
      type: trapezoid
      params: [0, 89.76602287080247, 172.26482720145583, 190.44015858402682]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -90, 9.364808055698342]
    - name: Zero
      type: triangle
      params: [-79.03775936173777, -30.13747330014824, 109.19794183811581]
    - name: Positive
      type: trapezoid
      params: [37.79699663455182, 80.92143075399498, 169.05029225644194, 189.19360658143648]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1770395312330857, -0.9697732716421608, -0.5, 0.3548225222713826]
    - name: Zero
      type: triangle
      params: [-0.5335753880492583, -0.01241837576099772, 0.6434845899306444]
    - name: Right
      type: trapezoid
      params: [-0.2537742610027886, 0.8091581412293636, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Left, rel_heading_deg: Positive}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Ahead, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Ahead, rel_heading_deg: Positive}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Negative}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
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
      params: [-180, -180, -103.4593387144429, -5.4597249092657405]
    - name: Zero
      type: triangle
      params: [-124.88449503240295, 43.24437724432467, 76.45923343759742]
    - name: Positive
      type: trapezoid
      params: [0, 90, 197.53041848780055, 202.22260289986437]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-169.77227406486986, 71.81094467290121, 300, 663.7657055614895]
    - name: Medium
      type: triangle
      params: [352.65197384619387, 719.4593227365892, 900]
    - name: High
      type: trapezoid
      params: [600, 900, 1185.0964040826977, 1200]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.040999695804679076, 0.10450436270093658, 0.22199246410552603, 0.3249123417447276]
    - name: Medium
      type: triangle
      params: [0.37930133616174133, 0.530035863050112, 0.75]
    - name: High
      type: trapezoid
      params: [0.43698669790790756, 0.7806546340371968, 1.017722871064084, 1.0342563602640367]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: High}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Negative, d_h_m: High}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Zero, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Zero, d_h_m: High}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Positive, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Positive, d_h_m: Medium}
    then: {a_threat: Medium}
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
      params: [-1.1383788151832175, -0.9365640986806247, -0.5, 0.03631377005200738]
    - name: Zero
      type: triangle
      params: [-0.5, 0.12308003702820991, 0.5]
    - name: Right
      type: trapezoid
      params: [0.0370096877991716, 0.3634464564773925, 1.100336057553133, 1.2106124981184443]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-216.9509096154252, -212.6571758618659, -98.49257964777705, 0]
    - name: Zero
      type: triangle
      params: [-90, -35.06957938572144, 5.061996107230733]
    - name: Positive
      type: trapezoid
      params: [-23.848234384222263, 90, 151.1917285504943, 190.09011149521143]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0647835143358346, -1, -0.5, -0.11496509330750988]
    - name: Zero
      type: triangle
      params: [-0.5177431428891979, -0.007742422885185817, 0.45530234169229894]
    - name: Right
      type: trapezoid
      params: [0.09083305179380108, 0.3631402021311763, 1, 1.0556431392639323]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Right}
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
    then: {a_sense: Zero}
- name: A3
  description: 'heading change: the sense, larger when close'
  inputs:
  - name: a_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0876239738604552, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, -0.010222420168402566, 0.5]
    - name: Right
      type: trapezoid
      params: [-0.07051891134267241, 0.3501655080436403, 1, 1.188474634188112]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-29.442532266275485, 2.9862244995015037, 182.04588748192833, 600]
    - name: Medium
      type: triangle
      params: [300, 523.5760594190536, 892.667078488679]
    - name: High
      type: trapezoid
      params: [600, 897.6332626713631, 1200, 1200]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90, -75.54703313352245, -34.11268071734544, 0]
    - name: Zero
      type: triangle
      params: [-45, 5.2345254353135, 45]
    - name: Right
      type: trapezoid
      params: [0, 45, 88.73263710950468, 90]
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
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Medium}
    then: {dpsi_ca_deg: Zero}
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
      params: [-0.048966662994364876, -0.03564872690887942, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.16241199830927427, 0.4728006846882728, 0.75]
    - name: High
      type: trapezoid
      params: [0.6110677018549426, 0.75, 0.9760010745760396, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-72.88478235475054, -62.98535498590813, -20, 5.611522272791634]
    - name: Zero
      type: triangle
      params: [-30.568180088347532, 8.75451315127532, 20.57446381732343]
    - name: Positive
      type: trapezoid
      params: [-14.721597377708308, 8.548253115505283, 65.09249484238626, 65.09249484238626]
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
      params: [-5, 0.3822801386488806, 1.770283046278411]
    - name: Increase
      type: trapezoid
      params: [0, 3.220115249016147, 8.7854809497356, 10.981149437684392]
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
    then: {dvx_ca_mps: Decrease}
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
      params: [-300, -300, -52.327214772573754, 32.3489088387165]
    - name: Level
      type: triangle
      params: [-51.74982089591818, -4.3417101603432355, 60]
    - name: Below
      type: trapezoid
      params: [0, 2.6710364771560187, 251.4679374792155, 300]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-181.01665635353095, -168.1508530976658, -87.98208670285885, -49.217334344225975]
    - name: Zero
      type: triangle
      params: [-50, 0, 43.81068824381169]
    - name: Positive
      type: trapezoid
      params: [45.126005260277125, 62.219538173886605, 192.76500366957026, 221.2083346895838]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.1938738043206767, -1.1897506411539098, -0.5, 0.1884180017811132]
    - name: Zero
      type: triangle
      params: [-0.5, 0.15543755359272962, 0.15543755359272962]
    - name: Climb
      type: trapezoid
      params: [0, 0.5, 1, 1.2882335063909727]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Zero}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Positive}
    then: {b_sense: Zero}
  - if: {d_v_m: Level, dh_target_m: Negative}
    then: {b_sense: Zero}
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
      params: [0, 14.275334550910637, 75, 141.21489407266318]
    - name: Medium
      type: triangle
      params: [75, 150, 215.56966962505842]
    - name: High
      type: trapezoid
      params: [150, 248.88892555424394, 310.3299618651341, 316.84671836903453]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.070929821059696, -10, -5.423981866843938, 0]
    - name: Zero
      type: triangle
      params: [-4.614149727072711, 1.0224886765382561, 3]
    - name: Positive
      type: trapezoid
      params: [-0.14521343399442524, 3, 10.655646460870917, 11.318181211898448]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.02535408686093403, 0.034471119160872914, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.4003044298158142, 0.5956588773284917]
    - name: High
      type: trapezoid
      params: [0.48590293910846855, 0.7650229660456361, 0.9900675968593006, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {b_threat: Medium}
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
      params: [-1, -0.7952297080556584, -0.5759358016064431, 0.02897141468021544]
    - name: Zero
      type: triangle
      params: [-0.5, -0.18883274303778047, 0.6056618661991165]
    - name: Climb
      type: trapezoid
      params: [0, 0.47217384813976276, 1, 1]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.040656612778050695, 0.32714176684507473, 0.5079785570984067]
    - name: Medium
      type: triangle
      params: [0.28238224701937087, 0.5239909213479218, 0.812552997250384]
    - name: High
      type: trapezoid
      params: [0.6189388649943588, 0.7642069397185557, 0.9315009123180089, 1.0015218328909004]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-183.19545173357525, -122.6817545666243, -62.0059132189073, -16.915755229701713]
    - name: Zero
      type: triangle
      params: [-93.82108624266385, 1.9006549862382673, 66.19708873072122]
    - name: Up
      type: trapezoid
      params: [0, 75, 126.53394246702584, 150]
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
    then: {dh_ca_m: Up}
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
      params: [-0.003053540249662609, 0, 0.27426054093887237, 0.4786524732882687]
    - name: Medium
      type: triangle
      params: [0.24368827279889638, 0.5119543911478928, 0.5795916054318262]
    - name: High
      type: trapezoid
      params: [0.5, 0.7783140686695255, 1.00219942972738, 1.023667402168332]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.829973809417032, -9.690498687290596, -3, 0]
    - name: Zero
      type: triangle
      params: [-3, 1.3857396036474416, 4.986149291451266]
    - name: Positive
      type: trapezoid
      params: [-2.5492597181557906, 2.1994391951841723, 8.734324825388276, 10]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-5.774026195937471, -5, -2.5, 0]
    - name: Zero
      type: triangle
      params: [-2.170774811198511, 0, 2.5]
    - name: Increase
      type: trapezoid
      params: [0, 3.464385625870473, 3.822403167338618, 5]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Zero}
    then: {dvz_ca_mps: Increase}
  - if: {b_threat: Low, v_z_mps: Positive}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Increase}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Increase}
  - if: {b_threat: High, v_z_mps: Zero}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Positive}
    then: {dvz_ca_mps: Increase}
- name: C1
  description: 'horizontal urgency: close and closing'
  inputs:
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-31.586460946265976, 52.44459353160159, 300, 710.2562990067394]
    - name: Medium
      type: triangle
      params: [300, 600, 946.5131386624572]
    - name: High
      type: trapezoid
      params: [842.8806587207621, 900, 1200, 1200]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-67.80468383653252, -67.59479169643771, -31.510216789901342, -0.720133552560104]
    - name: Zero
      type: triangle
      params: [-20.914906755015583, -2.961074584406196, 20.2608806657197]
    - name: Positive
      type: trapezoid
      params: [5.906983100330704, 20, 60, 65.49523421585711]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.023719225739565378, 0.13784660818466904, 0.24945706045818938, 0.5122376196996117]
    - name: Medium
      type: triangle
      params: [0.1446694188011204, 0.5, 0.689482573602687]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1.0432471415531215]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_h_m: Low, v_x_mps: Negative}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Low, v_x_mps: Zero}
    then: {c_h_urgency: Low}
  - if: {d_h_m: Low, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: Medium, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Zero}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: Medium}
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
      params: [0, 7.6352139705477144, 75, 147.47649009706893]
    - name: Medium
      type: triangle
      params: [75, 150, 230.06865050840335]
    - name: High
      type: trapezoid
      params: [150, 213.70372295227318, 270.0328453849878, 308.453959712737]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.26435349994649, -9.954735277654299, -3, 0]
    - name: Zero
      type: triangle
      params: [-3.4577855967935927, -1.746098683587532, 4.7725591404488945]
    - name: Positive
      type: trapezoid
      params: [1.5657701608150478, 1.5657701608150478, 10, 11.040511286301664]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.06002452178595352, 0.25, 0.48894957484087614]
    - name: Medium
      type: triangle
      params: [0.3611239444922588, 0.502126955176224, 0.6133213613969832]
    - name: High
      type: trapezoid
      params: [0.5284405031236658, 0.75, 1, 1.0501113023487192]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {c_v_dominance: Medium}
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
      params: [-0.13689216888333053, 0, 0.25, 0.45923257588836214]
    - name: Medium
      type: triangle
      params: [0.25, 0.47164499556687206, 0.7082293596822078]
    - name: High
      type: trapezoid
      params: [0.5691272588966257, 0.7413577758695294, 1.0368667656423152, 1.0645041256539824]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.13602714961374537, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.30029484119481553, 0.5663456335424089, 0.75]
    - name: High
      type: trapezoid
      params: [0.36241693124125407, 0.7577482964464513, 0.9273478570831254, 0.9900210567708975]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [-0.08506138449256753, -0.01115793499236873, 0.3651809550657586, 0.5346769856988738]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.6805572612966964]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9768930745971869, 1.0362748768904395]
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
