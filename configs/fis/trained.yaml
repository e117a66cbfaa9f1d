format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release4.yaml
  seed: 1
  generations: 40
  selected_generation: 25
  ga:
    library: deap 1.4
    population: 24
    generations: 40
    cxpb: 0.6
    mutpb: 0.5
    indpb: 0.08
    sigma_frac: 0.06
    tournament: 3
    elite: 2
    fitness: normalised
    validate_every: 5
    seed_output: w_h
    alone_weight: 1.0
    override_weight: 0.0
    batch: 32
  fitness: {name: normalised, start: 26.369698, best: 8.155461}
  training_scenarios: {count: 560, sha256: c3e2bd63587c5fe700df487ca652c8dfe30c6934390620cacb6f61241f721d64}
  alone_scenarios: [alone-00000.yaml, alone-00001.yaml, alone-00002.yaml, alone-00003.yaml, alone-00004.yaml, alone-00005.yaml,
    alone-00006.yaml, alone-00007.yaml, alone-00008.yaml, alone-00009.yaml, alone-00010.yaml, alone-00011.yaml, alone-00012.yaml,
    alone-00013.yaml, alone-00014.yaml, alone-00015.yaml, alone-00016.yaml, alone-00017.yaml, alone-00018.yaml, alone-00019.yaml,
    paper-head-on.yaml]
  config:
    file: null
    well_clear: true
    well_clear_fis_first: false
  validation:
    generation: 25
    encounters: 150
    nmac: 21
    nmac_without: 150
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 23
    median_extra_path_pct: 2.8250175037771275
    fitness: 4.665815776336066
  command: fisra train --scenarios configs/scenarios/train configs/scenarios/train-mixed configs/scenarios/train-recorded
    --validation configs/scenarios/validation configs/scenarios/validation-recorded --alone configs/scenarios/paper-head-on.yaml
    configs/scenarios/train-alone --start configs/fis/release4.yaml --seed 1 --generations 40 --population 24 --batch 32 --workers
    2 --out configs/fis/trained.yaml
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
      params: [-153.84162947132836, -153.84162947132836, -43.54680575505631, 61.335910102901664]
    - name: Ahead
      type: triangle
      params: [-40.6291240078031, 0, 64.71856800850908]
    - name: Right
      type: trapezoid
      params: [13.566874322539869, 60, 140.74449001052102, 224.80714994342935]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-174.93355289124565, -137.53572012035679, -55.15610560808968, -24.781249131215628]
    - name: Zero
      type: triangle
      params: [-90.33220095335993, 64.1928604648588, 121.05499617810547]
    - name: Positive
      type: trapezoid
      params: [-46.095432630696344, 77.05083332574071, 161.57851227796706, 162.5310104122875]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-0.8940460506757286, -0.8034683759189317, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.45153307993167224, 0, 0.7346485870538499]
    - name: Right
      type: trapezoid
      params: [0, 0.315828498589887, 1.080013172635078, 1.1556414707208256]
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
    then: {a_geom_sense: Zero}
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
      params: [-252.47612626646156, -180, -106.65571614084817, 9.60206965141902]
    - name: Zero
      type: triangle
      params: [-90, -20.457718732119982, 67.2390600635615]
    - name: Positive
      type: trapezoid
      params: [-38.648258442341, 101.59786867146495, 180, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [1.969628452707357, 1.969628452707357, 209.5815887079002, 688.0352162961299]
    - name: Medium
      type: triangle
      params: [370.6556038236088, 652.0468530109355, 1019.9801720984927]
    - name: High
      type: trapezoid
      params: [595.2091382006557, 818.1907621844925, 832.5131477578846, 1068.8496527729458]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.11237770614063045, 0.01861005809826425, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25038218354018876, 0.4687065982819063, 0.75]
    - name: High
      type: trapezoid
      params: [0.39699661451849005, 0.6834377054270022, 0.9874860061345165, 1.1622297950076026]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Negative, d_h_m: High}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Medium}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: High}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Positive, d_h_m: Low}
    then: {a_threat: High}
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
      params: [-1.1383723974548676, -0.8052442261415393, -0.6724028823077881, -0.09865880691634257]
    - name: Zero
      type: triangle
      params: [-0.3678399058851557, 0.22961884192025273, 0.4467858758862679]
    - name: Right
      type: trapezoid
      params: [0.12102069471820837, 0.6287653953154919, 0.8622654953209843, 1.0230613752048934]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-226.2151478778161, -180, -110.92303905133579, 18.5437871512296]
    - name: Zero
      type: triangle
      params: [-59.966397204927304, 3.91802430737254, 95.06055317963126]
    - name: Positive
      type: trapezoid
      params: [-104.30682762021058, 76.11866456413246, 169.2363739374898, 180.64507200631337]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -0.983931119018944, -0.5, -0.06287431848057251]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.6048783037659171]
    - name: Right
      type: trapezoid
      params: [0.0025918495541890803, 0.5402834181605268, 1, 1.123166713142429]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Right}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Right}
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
      params: [-1.0664938510616906, -1, -0.5682844511317287, -0.0550617169304949]
    - name: Zero
      type: triangle
      params: [-0.7094368849824895, -0.10836077633168945, 0.2712153786952355]
    - name: Right
      type: trapezoid
      params: [-0.09795756605162322, 0.5893276655932969, 0.7490842929489412, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-10.5229154716558, 30.60155763324135, 171.9667013386833, 740.3306333958968]
    - name: Medium
      type: triangle
      params: [300, 706.9130965228914, 816.8089450507724]
    - name: High
      type: trapezoid
      params: [600, 992.5233859426314, 1086.6998056097011, 1211.0413288983218]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-98.96917012654652, -92.20515734544882, -64.2222097871431, 0]
    - name: Zero
      type: triangle
      params: [-50.35014617689477, 5.560309411864652, 61.10691262413753]
    - name: Right
      type: trapezoid
      params: [0, 63.18026945356441, 82.65419203194526, 100.76465320529707]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: Medium}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: High}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: Medium}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Right}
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
      params: [0.03459030054127421, 0.11286649813919467, 0.23901515948132368, 0.5334402350161027]
    - name: Medium
      type: triangle
      params: [0.25, 0.3750945323269588, 0.7954532821682359]
    - name: High
      type: trapezoid
      params: [0.4394103848627865, 0.75, 1, 1.0619393894588445]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-66.0661797534457, -62.55371384964761, -33.89550183441433, -12.849319387992884]
    - name: Zero
      type: triangle
      params: [-24.88389679675633, 3.50063892797499, 20]
    - name: Positive
      type: trapezoid
      params: [-3.230935086521755, 10.066749119173732, 43.716559119838685, 51.72807592708969]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-11.502559112498782, -8.412452327746188, -3.2739841128076423, -0.9308002829606109]
    - name: Zero
      type: triangle
      params: [-5, -0.06683952346437952, 5.865765966160913]
    - name: Increase
      type: trapezoid
      params: [0.5028609534069389, 5, 10.241374102481021, 10.413210817786595]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_threat: Low, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: Low, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Low, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: Medium, v_x_mps: Negative}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: Medium, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: High, v_x_mps: Zero}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Positive}
    then: {dvx_ca_mps: Zero}
- name: B1
  description: move away vertically; co-altitude follows the target's side
  inputs:
  - name: d_v_m
    universe: [-300, 300]
    unit: m
    terms:
    - name: Above
      type: trapezoid
      params: [-373.2584277116449, -300, -60, 119.00333926310529]
    - name: Level
      type: triangle
      params: [-178.8949566943138, 0, 152.69312627279461]
    - name: Below
      type: trapezoid
      params: [16.14095295837283, 66.28396849292227, 300.5433708866464, 303.23362969423465]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-223.24324616653735, -221.67944385356594, -68.62651161540624, 0]
    - name: Zero
      type: triangle
      params: [-46.888395227037066, -46.888395227037066, 46.218149215569994]
    - name: Positive
      type: trapezoid
      params: [8.201396796076025, 50, 184.71229757446636, 216.46347924273329]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.133031955285971, -1.133031955285971, -0.5, -0.0896376553995629]
    - name: Zero
      type: triangle
      params: [-0.6674101905902834, 0.1389247057649503, 0.5886177890336609]
    - name: Climb
      type: trapezoid
      params: [-0.10101995973673449, 0.4767131954311886, 0.6444616189023451, 1.0875412234859425]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Zero}
    then: {b_sense: Zero}
  - if: {d_v_m: Above, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Negative}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Positive}
    then: {b_sense: Zero}
  - if: {d_v_m: Below, dh_target_m: Negative}
    then: {b_sense: Zero}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Descend}
  - if: {d_v_m: Below, dh_target_m: Positive}
    then: {b_sense: Zero}
- name: B2
  description: vertical threat from separation and vertical closure
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-25.978625035256847, 15.445054772153053, 22.151517812579335, 175.5239281773132]
    - name: Medium
      type: triangle
      params: [79.96970855290147, 107.54230878444056, 225]
    - name: High
      type: trapezoid
      params: [170.06662158657085, 207.94873328481575, 299.74272073955956, 319.665814108131]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.703981189964203, -10.703981189964203, -2.309461521189792, -0.450849087427234]
    - name: Zero
      type: triangle
      params: [-3, 2.8406307845799965, 2.8667521611840123]
    - name: Positive
      type: trapezoid
      params: [1.1018685565441424, 2.4671499247486564, 7.891843801252273, 15.278060507058115]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.07479142060941629, 0.2716959193557722, 0.5222690255907948]
    - name: Medium
      type: triangle
      params: [0.25, 0.511903516732653, 0.7215046396080917]
    - name: High
      type: trapezoid
      params: [0.40862071172480274, 0.7361874631648861, 1.051481345687514, 1.2209732343435022]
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
    then: {b_threat: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {b_threat: High}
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
      params: [-1.0705609349567144, -1, -0.37843955582984545, -0.22685497197688573]
    - name: Zero
      type: triangle
      params: [-0.6480527018997911, -0.03754561811715096, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0.22933683251390907, 0.40528823069967324, 0.6548353749421405, 0.865815442893105]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.12436691429198535, -0.0891898382581084, 0.31149284157810814, 0.4176937163055794]
    - name: Medium
      type: triangle
      params: [0.041887624903420184, 0.5, 0.6064323816076487]
    - name: High
      type: trapezoid
      params: [0.3389457629740624, 0.7414002703189153, 0.8131434954553132, 1.1225946671063691]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-160.90274735685944, -131.3252395155116, -57.99839566833629, -7.863461978185518]
    - name: Zero
      type: triangle
      params: [-75, 44.38816233133795, 90.42691691008449]
    - name: Up
      type: trapezoid
      params: [19.344881074384556, 88.34344152755396, 154.89028855113688, 194.46054517751057]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Up}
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
      params: [-0.14272298254694887, -0.01616384213494955, 0.21489975523186045, 0.44678771654771215]
    - name: Medium
      type: triangle
      params: [0.1906794470959728, 0.5569394708939492, 0.75]
    - name: High
      type: trapezoid
      params: [0.48781816859519106, 0.746417130649714, 1.0173819554112373, 1.0688174656996605]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-13.084791334066933, -10.379775646944001, -4.61509177436659, 0.03821096385117682]
    - name: Zero
      type: triangle
      params: [-5.422228412009896, 2.853993161975948, 3.8208493710540736]
    - name: Positive
      type: trapezoid
      params: [0, 3.2226457823583594, 10.888933493176637, 14.609039416671509]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-4.056717924548383, -2.619988843959823, -2.443297411169893, 0]
    - name: Zero
      type: triangle
      params: [-3.0107951254367022, -0.38554565994244366, 2.682285058704841]
    - name: Increase
      type: trapezoid
      params: [0.7634411946608805, 2.8441895256600325, 5.389459406311369, 5.389459406311369]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Increase}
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
      params: [-263.5257547557079, 74.43467925928215, 398.8662403601273, 600]
    - name: Medium
      type: triangle
      params: [328.221032996592, 791.1543128423922, 954.8731625495184]
    - name: High
      type: trapezoid
      params: [619.4037788507062, 828.3414944036205, 1131.7954988530157, 1356.675543809999]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-74.01909980845491, -60, -19.074031821531904, 31.598242531234742]
    - name: Zero
      type: triangle
      params: [-8.558614935140458, 1.9426827509441111, 32.242479799524254]
    - name: Positive
      type: trapezoid
      params: [0.6685940750782908, 11.024941226560092, 59.66077916182632, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.04216254206841468, -0.0035793831778634325, 0.16980282174293404, 0.48578252737536565]
    - name: Medium
      type: triangle
      params: [0.2638968360015306, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.6324748713208695, 0.6922110732022134, 0.8411708859826413, 1.1541663397795188]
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
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: Low}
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
      params: [0, 25.327341231686287, 68.85324857643593, 173.43427083500737]
    - name: Medium
      type: triangle
      params: [95.2047394485708, 150, 206.2919025705132]
    - name: High
      type: trapezoid
      params: [213.33805116294394, 225, 250.21366878274046, 296.20235380487134]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.414845483863013, -9.183808973820225, -9.18346867440494, -1.2016139881512484]
    - name: Zero
      type: triangle
      params: [-4.740328963245457, 0.340374837642608, 1.626477144611945]
    - name: Positive
      type: trapezoid
      params: [0, 3.815463245378842, 9.690834706631396, 11.173863856418457]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.07640267043392315, 0.031704592288412534, 0.42268325149881847, 0.4483790665852321]
    - name: Medium
      type: triangle
      params: [0.20731077422487582, 0.6235346230647764, 0.7331037579494337]
    - name: High
      type: trapezoid
      params: [0.47496561049168146, 0.7429023138455733, 0.8739080190005446, 1.0480414638464668]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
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
      params: [-0.10648429820890049, -0.023922829391963385, 0.331746734121248, 0.6480992591423212]
    - name: Medium
      type: triangle
      params: [0.2237148484935003, 0.5154073019885567, 0.8889331408565437]
    - name: High
      type: trapezoid
      params: [0.5192380998295791, 0.75, 0.9338363711930652, 1.4232225123426987]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.02774479738212647, 0.037901687840144735, 0.22500861067790184, 0.4600856779389678]
    - name: Medium
      type: triangle
      params: [0.3364936555610938, 0.44991525723523784, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.4859722496738809, 0.6076618833534703, 0.8547277344101762, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10683697200237696, 0.09389728109434278, 0.21565075296832592, 0.45900581907287985]
    - name: Medium
      type: triangle
      params: [0.2901898876935523, 0.4590242637480197, 0.885408299216329]
    - name: High
      type: trapezoid
      params: [0.5, 0.7799557392154812, 1, 1.0218673407552277]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: High}
