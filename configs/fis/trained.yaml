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
  fitness: {name: normalised, start: 2.526876, best: 2.044841}
  training_scenarios: {count: 40, sha256: 75d48d5a65e514c3e12115828bc7778edb0854d6f00101bea774ea1ca08204e9}
  validation:
    generation: 30
    encounters: 100
    nmac: 8
    nmac_without: 100
    risk_ratio: 0.08
    induced_nmac: 0
    collisions: 9
    median_extra_path_pct: 4.302476235085235
    fitness: 2.015104680364401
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
      params: [-178.92854668752966, -141.16802121716307, -50.52409911841462, 0]
    - name: Ahead
      type: triangle
      params: [-39.72606409379111, 0, 26.514552267538164]
    - name: Right
      type: trapezoid
      params: [0, 56.00457002098183, 180, 199.33159686330984]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -160.0212710966573, -58.57209886524539, 9.911624895709224]
    - name: Zero
      type: triangle
      params: [-27.827122103244363, 10.727143624783533, 90]
    - name: Positive
      type: trapezoid
      params: [-18.542005788603173, 121.1942484078652, 180, 182.1315035938103]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.4261589975396833, -1.1299299292400224, -0.48051440101565335, 0]
    - name: Zero
      type: triangle
      params: [-0.5, -0.000137149246407559, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1, 1.1984483074858985]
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
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Right, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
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
      params: [-182.58346417619376, -180, -84.28535651075066, -22.533234318412074]
    - name: Zero
      type: triangle
      params: [-68.30276654910507, 0, 84.07483676390066]
    - name: Positive
      type: trapezoid
      params: [-8.76032947933484, 117.69265194460885, 167.83789874664328, 180]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-40.52297849250792, 0, 200.1689656256985, 639.3294505183637]
    - name: Medium
      type: triangle
      params: [358.0336248210749, 636.6739410096927, 802.1774570502829]
    - name: High
      type: trapezoid
      params: [453.6836177592271, 900, 1200, 1228.8033250778533]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.09472137152491997, 0.25, 0.39227167048477174]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.8432440459325619]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1.0714960282997443]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: High}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Low}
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
    then: {a_threat: High}
- name: A5
  description: geometry decides the sense; with none, turn the way the target lies
  inputs:
  - name: a_geom_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1171843006881257, -0.8800551218532627, -0.698760741041409, 0]
    - name: Zero
      type: triangle
      params: [-0.5397385039191763, 0.19482136969075198, 0.5]
    - name: Right
      type: trapezoid
      params: [0.29308848477944816, 0.5932132685638478, 0.8364712287771683, 1]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-214.43124129559843, -180, -118.64344655342963, -12.08870430125656]
    - name: Zero
      type: triangle
      params: [-83.8866543028043, -1.4282101038507546, 90]
    - name: Positive
      type: trapezoid
      params: [10.475695028135153, 114.82414193126016, 180, 198.93927441795472]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0267527603358102, -1, -0.4911173318549397, 0.08939020355107725]
    - name: Zero
      type: triangle
      params: [-0.5, 0.06745484591728727, 0.7374938358212477]
    - name: Right
      type: trapezoid
      params: [0.0025918495541890803, 0.5730855616732283, 0.9890856473798233, 1.0322410031520939]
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
    then: {a_sense: Left}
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
      params: [-1.1488405616387758, -0.7769124720169412, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.41747484403665863, 0.010192465009516358, 0.40906604187867807]
    - name: Right
      type: trapezoid
      params: [0.3596034671914219, 0.37367347372826787, 1, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 51.3087310604283, 257.8669521686562, 661.0647059640189]
    - name: Medium
      type: triangle
      params: [418.37059018595403, 600, 900]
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
      params: [-88.99190492120717, -88.99190492120717, -45, 0]
    - name: Zero
      type: triangle
      params: [-45, 0.8135880535189384, 34.77300946341088]
    - name: Right
      type: trapezoid
      params: [18.764544517179196, 61.444657270605255, 82.65419203194526, 94.91970911415571]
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
    then: {dpsi_ca_deg: Right}
- name: A4
  description: slow the closure when the threat is high and closing
  inputs:
  - name: a_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5069053579844345]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.8047779514709709]
    - name: High
      type: trapezoid
      params: [0.5517693371848282, 0.75, 1, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -58.936684010090076, -12.12089026534836, 0]
    - name: Zero
      type: triangle
      params: [-20, 0, 20]
    - name: Positive
      type: trapezoid
      params: [-27.551458289202582, 2.9875833565227357, 60, 61.74430568097367]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-10, -9.97417922566459, -5, 3.5113351058107334]
    - name: Zero
      type: triangle
      params: [-5.929559815393849, -1.5958078290602946, 5.848004092359064]
    - name: Increase
      type: trapezoid
      params: [3.2978876099583787, 5, 9.850608856155826, 10]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_threat: Low, v_x_mps: Negative}
    then: {dvx_ca_mps: Decrease}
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
      params: [-271.39389045227784, -271.39389045227784, -58.84473555584369, 11.688885749876533]
    - name: Level
      type: triangle
      params: [-60, -5.23547387080373, 82.26714450485446]
    - name: Below
      type: trapezoid
      params: [0, 52.25343733710009, 293.4678879016024, 300]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-200, -200, -56.803067101367766, -29.879158612083096]
    - name: Zero
      type: triangle
      params: [-50, 0, 87.72449638191495]
    - name: Positive
      type: trapezoid
      params: [0, 50, 197.65093619439108, 221.4122703161045]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.2123301459899698, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.3236255078407053, 0, 0.5]
    - name: Climb
      type: trapezoid
      params: [0.05153411241085494, 0.5, 1.0360728495888587, 1.1837407512006504]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Climb}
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
      params: [-30.203301425000145, 0, 75, 138.3604444565876]
    - name: Medium
      type: triangle
      params: [75, 133.76949548246674, 225]
    - name: High
      type: trapezoid
      params: [131.62675864965655, 225, 293.11778231122236, 320.896681050011]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -8.967645320251755, -3, 0.8977285127251788]
    - name: Zero
      type: triangle
      params: [-3, 0, 3.2486777663360824]
    - name: Positive
      type: trapezoid
      params: [1.772370462594022, 5.650121058685842, 10.389977236207846, 10.389977236207846]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.13639498537273653, 0.17708399048877144, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.7007663128122431]
    - name: High
      type: trapezoid
      params: [0.5, 0.6438746743613046, 1, 1]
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
    then: {b_threat: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {b_threat: Low}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {b_threat: Low}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {b_threat: High}
- name: B3
  description: 'altitude change: the sense, scaled by the threat'
  inputs:
  - name: b_sense
    universe: [-1, 1]
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.2194924046102145, -1.0657725300194107, -0.4440046308218156, -0.19082022253964945]
    - name: Zero
      type: triangle
      params: [-0.6109432783447868, 0.03872945647411582, 0.5]
    - name: Climb
      type: trapezoid
      params: [0.010336728084915797, 0.5, 0.902125035106692, 1.118827805353568]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.164489276113146, 0.04510275449407115, 0.09945663821625686, 0.6922510845834764]
    - name: Medium
      type: triangle
      params: [0.274440128590212, 0.5, 0.7424150017367358]
    - name: High
      type: trapezoid
      params: [0.5, 0.7256592370640531, 1, 1]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-153.66787059757706, -151.39345817443686, -138.6179573575481, 2.672767431014176]
    - name: Zero
      type: triangle
      params: [-63.852995126193, 0, 76.55305121608885]
    - name: Up
      type: trapezoid
      params: [16.975236067723873, 75, 159.58787788735904, 169.83269173488608]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Up}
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
      params: [-0.17862970089082547, 0.06954325670999727, 0.3263989216261452, 0.5433551621758717]
    - name: Medium
      type: triangle
      params: [0.3519064423036248, 0.4758277795039417, 0.75]
    - name: High
      type: trapezoid
      params: [0.5299321233568289, 0.746417130649714, 1, 1.0818981190496295]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.842080370741552, -9.216209624035988, -4.0904436752907385, -1.66139080597668]
    - name: Zero
      type: triangle
      params: [-4.598592964810918, 0.9905672234611974, 3.30515149371858]
    - name: Positive
      type: trapezoid
      params: [-2.024776780982962, 0.5834380638147683, 10, 10]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-5, -5, -2.5, -0.281087049726178]
    - name: Zero
      type: triangle
      params: [-2.5, -0.13837619303419024, 2.2259864058452115]
    - name: Increase
      type: trapezoid
      params: [0.8538041556017129, 1.6735510643794005, 4.887997093267823, 5.545601673073775]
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
    then: {dvz_ca_mps: Increase}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: High, v_z_mps: Zero}
    then: {dvz_ca_mps: Increase}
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
      params: [-63.329821658148774, 0, 300, 600]
    - name: Medium
      type: triangle
      params: [300, 885.9398920513828, 900]
    - name: High
      type: trapezoid
      params: [479.0624233895298, 900, 1200, 1249.989419721839]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-72.51346330931494, -60, -20, 5.192962682243993]
    - name: Zero
      type: triangle
      params: [-28.931459364629305, 0, 20]
    - name: Positive
      type: trapezoid
      params: [0, 14.68911057861793, 60, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.1311305238899185, 0, 0.25, 0.476868728801662]
    - name: Medium
      type: triangle
      params: [0.302068818472711, 0.4913763633159714, 0.72167037327219]
    - name: High
      type: trapezoid
      params: [0.5, 0.7707845096205156, 1.0090318559335933, 1.1536460241893958]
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
    then: {c_h_urgency: Low}
- name: C2
  description: 'vertical dominance: already apart vertically and not closing'
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-3.7862937891240067, 7.188753329062547, 97.40832357071511, 172.69973094071491]
    - name: Medium
      type: triangle
      params: [75, 150.44338137527586, 206.2919025705132]
    - name: High
      type: trapezoid
      params: [177.43609323365777, 225, 283.1773292774401, 321.75428920805655]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -4.8289487880539195, -0.5038636770403604]
    - name: Zero
      type: triangle
      params: [-4.573406161358961, -0.255205454123168, 3]
    - name: Positive
      type: trapezoid
      params: [-0.35285783797151143, 2.6623978654701035, 8.225949325740869, 9.239559825720367]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.03293611964239725, 0.03293611964239725, 0.24706801722060073, 0.619921049292415]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.6816939648346176]
    - name: High
      type: trapezoid
      params: [0.5435133256367909, 0.75, 0.9546472041042459, 1]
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
    then: {c_v_dominance: High}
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
      params: [-0.01580033998880277, 0, 0.22896496391936874, 0.5]
    - name: Medium
      type: triangle
      params: [0.267913846394898, 0.5, 0.6913382898765194]
    - name: High
      type: trapezoid
      params: [0.30332467917968264, 0.75, 1, 1.0221198055883134]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.011684350549264162, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.34346900606612923, 0.612345772691192, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.5006315316761829, 0.75, 1, 1]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [0.029698614785389356, 0.06131996529557214, 0.19523914797620717, 0.42456446313739415]
    - name: Medium
      type: triangle
      params: [0.34551902373764376, 0.517897059784166, 0.7855285609386967]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Low}
