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
  fitness: {name: normalised, start: 4.877527, best: 2.917733}
  training_scenarios: {count: 40, sha256: 8fbd74634ffe3ff2e2add4b4bbd2910e3292133984c80d56a32336319bae4340}
  validation:
    generation: 30
    encounters: 100
    nmac: 13
    nmac_without: 100
    risk_ratio: 0.13
    induced_nmac: 0
    collisions: 17
    median_extra_path_pct: 7.243287924025198
  command: fisra train train --scenarios configs/scenarios/train --validation configs/scenarios/validation --seed 1 --generations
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
      params: [-201.03135455952602, -186.87446417110212, -60, 7.351178277121544]
    - name: Ahead
      type: triangle
      params: [-60, 19.129533882878192, 85.32911158626058]
    - name: Right
      type: trapezoid
      params: [39.81468486403109, 60, 128.46260252493312, 177.505704907699]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -177.62334489111123, -90, 18.608768349684862]
    - name: Zero
      type: triangle
      params: [-90, 8.121729463687, 57.94405209399467]
    - name: Positive
      type: trapezoid
      params: [0, 90, 170.74687418772137, 180]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.165024247755477, -1, -0.5, -0.06817282611232242]
    - name: Zero
      type: triangle
      params: [-0.5, 0.23035499380061158, 0.5211440341636409]
    - name: Right
      type: trapezoid
      params: [-0.2335228951492214, 0.5, 1, 1]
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
    then: {a_geom_sense: Right}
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
      params: [-180, -180, -59.987467400410246, -22.701315965039875]
    - name: Zero
      type: triangle
      params: [-107.94988446433925, -28.936293766035035, 90]
    - name: Positive
      type: trapezoid
      params: [0, 104.7149684314319, 148.83690263076875, 176.03527696457138]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-42.14200070098253, 56.83148130045162, 262.51030469632303, 600]
    - name: Medium
      type: triangle
      params: [237.19251577534936, 445.28234995264177, 916.8985346044763]
    - name: High
      type: trapezoid
      params: [520.7601073833923, 900, 1197.5592669870719, 1275.2737423928288]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.001124006675427218, 0.026524917489595467, 0.25, 0.45186979899404917]
    - name: Medium
      type: triangle
      params: [0.1317328373083994, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.7864438597218957, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: High}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Negative, d_h_m: High}
    then: {a_threat: High}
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
      params: [-0.9364598273502917, -0.8187369160379977, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.43878996281812865, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1, 1]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -98.49257964777705, 0]
    - name: Zero
      type: triangle
      params: [-57.29216229285401, 0, 100.04475775510531]
    - name: Positive
      type: trapezoid
      params: [-12.451495415607432, 59.70043077993223, 164.40182288734314, 192.00881349595215]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -0.9239901078788554, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.6681665306660516, -0.08161013365295844, 0.3666665412296271]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 1, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Zero, desired_turn_deg: Positive}
    then: {a_sense: Left}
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
      params: [-0.9277424530737604, -0.9277424530737604, -0.5087566215086172, -0.1953815573201098]
    - name: Zero
      type: triangle
      params: [-0.44497251773909513, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 0.8143538213183242, 1.49750145388992]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [47.3618295076745, 57.34291437206556, 300, 426.77764392156246]
    - name: Medium
      type: triangle
      params: [300, 600, 949.3048326529982]
    - name: High
      type: trapezoid
      params: [600, 900, 1169.2840852019908, 1200]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90, -64.97699821216975, -47.29055292706083, 0]
    - name: Zero
      type: triangle
      params: [-65.01881206569018, 0, 12.850372951550575]
    - name: Right
      type: trapezoid
      params: [-8.374161074922473, 24.48763584014298, 75.27698017753568, 89.15190373478086]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: Medium}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Left, d_h_m: High}
    then: {dpsi_ca_deg: Left}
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
      params: [-0.056324169508323, 0.07026709421394833, 0.2496772139231631, 0.47201419794180555]
    - name: Medium
      type: triangle
      params: [0.26848524406510665, 0.47988018128890164, 0.6754801238777993]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -48.150033837877075, -20, 0]
    - name: Zero
      type: triangle
      params: [-19.216642728994294, 0, 23.2921773197061]
    - name: Positive
      type: trapezoid
      params: [13.012873740388727, 13.012873740388727, 60, 60]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-10, -9.495811427798209, -4.0758107815952105, 0]
    - name: Zero
      type: triangle
      params: [-4.752201082750384, 0, 3.6582538816479486]
    - name: Increase
      type: trapezoid
      params: [-2.1286547974899084, 4.309763608899237, 10, 10]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_threat: Low, v_x_mps: Negative}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Low, v_x_mps: Zero}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: Low, v_x_mps: Positive}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: Medium, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: Medium, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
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
      params: [-300, -300, -60, -24.942469426482162]
    - name: Level
      type: triangle
      params: [-60, -10.670466257433208, 36.64241245738505]
    - name: Below
      type: trapezoid
      params: [22.536512845984245, 72.72716687106261, 300, 359.2112108903227]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-193.80482373184302, -152.87120490789488, -69.58237144289485, 0]
    - name: Zero
      type: triangle
      params: [-55.33665957556617, 0, 46.647392713270015]
    - name: Positive
      type: trapezoid
      params: [0, 48.97890021747653, 190.70988105439622, 221.2083346895838]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1, -1, -0.5405907323790939, 0]
    - name: Zero
      type: triangle
      params: [-0.3169124597552211, 0, 0.5255980256617907]
    - name: Climb
      type: trapezoid
      params: [0.07191065769602754, 0.6681848167415669, 1, 1.0696983225811]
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
    then: {b_sense: Zero}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Positive}
    then: {b_sense: Descend}
- name: B2
  description: vertical threat from separation and vertical closure
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-0.16819911059727513, 13.550460635248958, 75, 150]
    - name: Medium
      type: triangle
      params: [75, 150, 225]
    - name: High
      type: trapezoid
      params: [163.3472160665999, 194.96090398867622, 278.6357171497214, 317.07265195384673]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.890440065151312, -7.740148339093519, -3, 0.13730095972403336]
    - name: Zero
      type: triangle
      params: [-3, -1.147889364118285, 3]
    - name: Positive
      type: trapezoid
      params: [-2.8766906668031735, 5.0804694533171055, 10, 13.376509907264783]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.06416570408868756, 0.007982753253527253, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.7676370477966173, 1, 1.082860187395596]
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
    then: {b_threat: Low}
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
      params: [-1.1001031046271355, -1, -0.4423229540812054, 0.16044544353012424]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.4787055666565282]
    - name: Climb
      type: trapezoid
      params: [-0.06963136393738602, 0.40691570647300107, 1, 1.0592151840796433]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.7711437214451305]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.836808427202137, 0.9788805427718592]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-161.2839721353355, -150, -75, -48.92066803375265]
    - name: Zero
      type: triangle
      params: [-88.9146580954117, 0, 75]
    - name: Up
      type: trapezoid
      params: [0, 52.266832990996754, 150, 150]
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
    then: {dh_ca_m: Up}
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
      params: [0, 0, 0.4110742905760648, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.48094747659910886, 0.7554266838783857, 1, 1]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.954203187694697, -11.954203187694697, -2.868435971405291, -0.8821649334765208]
    - name: Zero
      type: triangle
      params: [-3, 0, 5.155559430794871]
    - name: Positive
      type: trapezoid
      params: [-0.16005619710664212, 3, 9.180793421857679, 10]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-4.818307417021298, -4.2571474056037, -1.6986429352878145, 0.38266302131588675]
    - name: Zero
      type: triangle
      params: [-2.5, 0, 2.2340649958767864]
    - name: Increase
      type: trapezoid
      params: [-1.1162712287602345, 1.3693426231861037, 4.5076509701683145, 5]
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
    then: {dvz_ca_mps: Increase}
  - if: {b_threat: High, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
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
      params: [-1.264038939504145, 47.61039006894171, 300, 616.3843007291428]
    - name: Medium
      type: triangle
      params: [300, 542.8672766645035, 946.5131386624572]
    - name: High
      type: trapezoid
      params: [494.69955472037935, 900, 1140.3507761488163, 1200]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-85.25830715546438, -58.145990705546446, -22.159174041831193, 0]
    - name: Zero
      type: triangle
      params: [-20.571168220780976, 0, 20]
    - name: Positive
      type: trapezoid
      params: [8.065710731024158, 24.513033109796815, 59.4823099450931, 67.09198786659013]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.1365101629151298, 0.10013001264389948, 0.28414198191447315, 0.4189405407312182]
    - name: Medium
      type: triangle
      params: [0.13542827964300985, 0.5517233791368208, 0.8120359123312724]
    - name: High
      type: trapezoid
      params: [0.5, 0.6536761583433137, 1.0127979290407316, 1.1016333616982337]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_h_m: Low, v_x_mps: Negative}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Low, v_x_mps: Zero}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Low, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: Medium, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Zero}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: High, v_x_mps: Negative}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: High, v_x_mps: Zero}
    then: {c_h_urgency: High}
  - if: {d_h_m: High, v_x_mps: Positive}
    then: {c_h_urgency: High}
- name: C2
  description: 'vertical dominance: already apart vertically and not closing'
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [14.538343539888801, 19.604753244998392, 75.50126827260144, 150]
    - name: Medium
      type: triangle
      params: [75, 119.77822537238387, 210.10468815253503]
    - name: High
      type: trapezoid
      params: [159.98901600159007, 225, 290.97601644495757, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -4.3768916127985555, 0]
    - name: Zero
      type: triangle
      params: [-3, -1.601421664849392, 3.833933663808729]
    - name: Positive
      type: trapezoid
      params: [-0.5029266949213669, 2.841050987687157, 10, 12.3212870635811]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.08978455457383654, -0.004655922120627696, 0.2174542225433983, 0.4415247558575629]
    - name: Medium
      type: triangle
      params: [0.31623643183090155, 0.3611239444922588, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1.0258040164421964, 1.0361790733504492]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: Medium}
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
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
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
      params: [-0.05481222694110128, 0, 0.35554149053923084, 0.3564707334622341]
    - name: Medium
      type: triangle
      params: [0.232236585152309, 0.4489553818972434, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1.116503511376203, 1.2267182783022197]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.2083623149731779, 0.5]
    - name: Medium
      type: triangle
      params: [0.3021472353346495, 0.514825646891043, 0.6471808278756946]
    - name: High
      type: trapezoid
      params: [0.5316279297290661, 0.7577482964464513, 1, 1]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [-0.023266767295790657, 0, 0.2636096538663669, 0.5]
    - name: Medium
      type: triangle
      params: [0.24943870518534186, 0.5653475866192034, 0.7319600815416387]
    - name: High
      type: trapezoid
      params: [0.5, 0.7702994208976544, 0.9889555838466242, 1.1493588243148187]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Medium}
