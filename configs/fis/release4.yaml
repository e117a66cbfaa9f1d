format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: manual.yaml
  seed: 1
  generations: 40
  selected_generation: 40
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
  fitness: {name: normalised, start: 4.086212, best: 1.335196}
  training_scenarios: {count: 40, sha256: df7332b2e9b2199cad0bd699235bb90429bea9f396681b7bca2848b10fd4a20d}
  validation:
    generation: 40
    encounters: 100
    nmac: 5
    nmac_without: 100
    risk_ratio: 0.05
    induced_nmac: 0
    collisions: 8
    median_extra_path_pct: 3.78757364508722
    fitness: 2.103233991228828
  command: fisra train --scenarios configs/scenarios/train --validation configs/scenarios/validation --seed 1 --generations
    40 --population 24 --workers 2 --out configs/fis/trained.yaml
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
      params: [-153.84162947132836, -153.84162947132836, -60, 3.962490167936899]
    - name: Ahead
      type: triangle
      params: [-60, 0, 64.71856800850908]
    - name: Right
      type: trapezoid
      params: [13.566874322539869, 60, 192.49909398122193, 224.80714994342935]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-210.88015679533234, -140.14998919911272, -90, -21.199928902247418]
    - name: Zero
      type: triangle
      params: [-113.16776906510728, 64.1928604648588, 90]
    - name: Positive
      type: trapezoid
      params: [-34.218317225911036, 67.9475732032513, 161.57851227796706, 189.9686702262718]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-0.9368597057095683, -0.8034683759189317, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.3158127445106503, 0, 0.48093272157579625]
    - name: Right
      type: trapezoid
      params: [0, 0.28609341670878063, 1, 1.1556414707208256]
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
      params: [-252.47612626646156, -180, -106.65571614084817, 9.102401684208628]
    - name: Zero
      type: triangle
      params: [-90, -20.457718732119982, 51.79947237820429]
    - name: Positive
      type: trapezoid
      params: [-24.901292400205964, 101.59786867146495, 180, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 12.647889120566397, 294.9201482874446, 604.9861500599429]
    - name: Medium
      type: triangle
      params: [300, 652.0468530109355, 926.0956722778104]
    - name: High
      type: trapezoid
      params: [600, 912.7898499249392, 991.9430147856197, 1068.8496527729458]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.07345707496871526, 0.01861005809826425, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.26895291501359175, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.39699661451849005, 0.75, 0.9874860061345165, 1.084671345094882]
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
    then: {a_threat: Medium}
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
      params: [-1.1383723974548676, -1, -0.6724028823077881, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0.22961884192025273, 0.3642387962233151]
    - name: Right
      type: trapezoid
      params: [-0.04162733420864909, 0.4124872730523049, 1, 1.0742545665349088]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-226.2151478778161, -180, -110.92303905133579, 40.03162322157969]
    - name: Zero
      type: triangle
      params: [-66.079742902123, 3.91802430737254, 85.97320759770105]
    - name: Positive
      type: trapezoid
      params: [-63.513883604278476, 90, 169.2363739374898, 191.40869806882358]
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
      params: [-0.5, 0, 0.6048783037659171]
    - name: Right
      type: trapezoid
      params: [0.0025918495541890803, 0.7071298982014143, 1, 1.0615833565712145]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Right}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Zero, desired_turn_deg: Zero}
    then: {a_sense: Zero}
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
      params: [-1.0664938510616906, -1, -0.5682844511317287, 0.05858115018553356]
    - name: Zero
      type: triangle
      params: [-0.7690283090097414, -0.11521065020247526, 0.39619114250775467]
    - name: Right
      type: trapezoid
      params: [-0.09795756605162322, 0.5, 0.749518504277155, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [19.301384039641185, 30.978513160361395, 254.94155255007414, 740.3306333958968]
    - name: Medium
      type: triangle
      params: [300, 706.9130965228914, 868.9669212788274]
    - name: High
      type: trapezoid
      params: [600, 954.478800608919, 1200, 1200]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90, -90, -64.2222097871431, 0]
    - name: Zero
      type: triangle
      params: [-50.35014617689477, 5.560309411864652, 45]
    - name: Right
      type: trapezoid
      params: [0, 45, 82.65419203194526, 90]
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
      params: [0, 0.02508490511165826, 0.3072450910738696, 0.5334402350161027]
    - name: Medium
      type: triangle
      params: [0.25, 0.37074382728115557, 0.7954532821682359]
    - name: High
      type: trapezoid
      params: [0.4394103848627865, 0.75, 1, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-66.0661797534457, -62.55371384964761, -25.65097742287045, -12.849319387992884]
    - name: Zero
      type: triangle
      params: [-24.88389679675633, 3.50063892797499, 20]
    - name: Positive
      type: trapezoid
      params: [-3.230935086521755, 10.066749119173732, 50.12988427635703, 61.21419220259725]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-11.292392156921286, -9.242573095089154, -3.741665571055922, -0.42699567762250257]
    - name: Zero
      type: triangle
      params: [-5, 0.15145906445144314, 5.865765966160913]
    - name: Increase
      type: trapezoid
      params: [0.5028609534069389, 5, 10, 10.413210817786595]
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
      params: [-353.62860731804415, -300, -60, 36.1902734183526]
    - name: Level
      type: triangle
      params: [-178.8949566943138, 0, 92.20388885661083]
    - name: Below
      type: trapezoid
      params: [16.14095295837283, 66.28396849292227, 300, 340.7796118966224]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-225.65250138494076, -212.0446806862817, -50, 0]
    - name: Zero
      type: triangle
      params: [-50, -46.888395227037066, 8.886256533629606]
    - name: Positive
      type: trapezoid
      params: [0, 50, 200, 216.46347924273329]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.133031955285971, -1, -0.5, -0.0896376553995629]
    - name: Zero
      type: triangle
      params: [-0.6674101905902834, 0, 0.5]
    - name: Climb
      type: trapezoid
      params: [-0.10101995973673449, 0.5876317342968846, 1.0004138330854078, 1.0875412234859425]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Zero}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Level, dh_target_m: Zero}
    then: {b_sense: Zero}
  - if: {d_v_m: Level, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Negative}
    then: {b_sense: Zero}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Climb}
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
      params: [1.8734626982956155, 14.097726043255793, 45.399376395584355, 150]
    - name: Medium
      type: triangle
      params: [79.96970855290147, 170.41639900865238, 225]
    - name: High
      type: trapezoid
      params: [163.2057731942211, 207.94873328481575, 300, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.703981189964203, -10, -2.309461521189792, 0]
    - name: Zero
      type: triangle
      params: [-3, -0.46544198403664666, 2.8406307845799965]
    - name: Positive
      type: trapezoid
      params: [1.1018685565441424, 1.83055074849998, 8.845431080816267, 12.051796442238532]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.06528661949527613, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.759716855784035]
    - name: High
      type: trapezoid
      params: [0.48113927315832955, 0.7361874631648861, 1, 1.0936819032282195]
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
    then: {b_threat: Medium}
- name: B3
  description: 'altitude change: the sense, scaled by the threat'
  inputs:
  - name: b_sense
    universe: [-1, 1]
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.0705609349567144, -1, -0.37843955582984545, -0.2275362143632629]
    - name: Zero
      type: triangle
      params: [-0.5, -0.03754561811715096, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0, 0.5185346484553146, 0.6714905891804888, 0.8782623836172216]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.13599959087070929, -0.06685477479985372, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.20322775604315937, 0.5, 0.6455102858107558]
    - name: High
      type: trapezoid
      params: [0.4194728814870312, 0.8006990964593905, 0.8709573037083128, 1.1225946671063691]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-158.4719396011714, -126.74006138706382, -50.33107500804316, -7.863461978185518]
    - name: Zero
      type: triangle
      params: [-75, -1.7904906023896014, 71.13356140826394]
    - name: Up
      type: trapezoid
      params: [16.975236067723873, 88.34344152755396, 154.89028855113688, 165.5096679314074]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Down}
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
      params: [-0.14272298254694887, 0.0319905560088408, 0.3270460285736878, 0.44678771654771215]
    - name: Medium
      type: triangle
      params: [0.1870889165397799, 0.5569394708939492, 0.75]
    - name: High
      type: trapezoid
      params: [0.48781816859519106, 0.75, 1, 1.0688174656996605]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.89992996646826, -10.224907129659497, -5.481523677560858, 0]
    - name: Zero
      type: triangle
      params: [-5.0822802391552795, 0.7386792861673181, 3.8208493710540736]
    - name: Positive
      type: trapezoid
      params: [0, 0, 10.888933493176637, 12.9632700643633]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-4.114429502260099, -3.895511093125858, -2.5, 0]
    - name: Zero
      type: triangle
      params: [-2.2085278319785555, -0.38554565994244366, 2.682285058704841]
    - name: Increase
      type: trapezoid
      params: [0.7634411946608805, 2.1961425767525395, 5.389459406311369, 5.389459406311369]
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
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Increase}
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
      params: [-52.43769289392718, 6.169729853157812, 398.8662403601273, 600]
    - name: Medium
      type: triangle
      params: [328.221032996592, 673.3038794171864, 878.0166881008389]
    - name: High
      type: trapezoid
      params: [499.90919770829186, 828.3414944036205, 1175.2176403600256, 1283.6406893292665]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-70.4617107037638, -60, -19.074031821531904, 31.598242531234742]
    - name: Zero
      type: triangle
      params: [-5.067878756336915, 1.7289445566842652, 32.242479799524254]
    - name: Positive
      type: trapezoid
      params: [0, 20, 59.66077916182632, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.0017896915889317163, 0.022654862755078754, 0.20990141087146702, 0.6140382082311538]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5731613834237536, 0.6966746965911681, 0.8411708859826413, 1.0679922719358983]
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
      params: [0, 0, 68.85324857643593, 143.9238258523597]
    - name: Medium
      type: triangle
      params: [100.0198929236834, 150, 206.2919025705132]
    - name: High
      type: trapezoid
      params: [204.54863153631283, 225, 250.21366878274046, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.414845483863013, -9.91612186032086, -5.323905843542303, -0.9576107254592814]
    - name: Zero
      type: triangle
      params: [-3.7489707185459755, 0.340374837642608, 2.084431068578857]
    - name: Positive
      type: trapezoid
      params: [0, 3, 10, 11.173863856418457]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.025819817114838866, 0.0012116601412660332, 0.3845652204710752, 0.5]
    - name: Medium
      type: triangle
      params: [0.18969560308320688, 0.6235346230647764, 0.6816939648346176]
    - name: High
      type: trapezoid
      params: [0.47496561049168146, 0.7429023138455733, 1, 1.0480414638464668]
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
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {c_v_dominance: Low}
- name: C3
  description: W_h, the horizontal weight; W_v = 1 - W_h
  inputs:
  - name: c_h_urgency
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10165359637356383, -0.015278148493079825, 0.290873367060624, 0.5569352214780351]
    - name: Medium
      type: triangle
      params: [0.20580100209860225, 0.5154073019885567, 0.8894504842505249]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1.3419321288943822]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.019364375893109582, 0.05726606373325432, 0.20511246050645002, 0.4789069742193747]
    - name: Medium
      type: triangle
      params: [0.30859338261806774, 0.45319551002554975, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.4859722496738809, 0.6076618833534703, 0.8550693503415572, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10683697200237696, 0, 0.25, 0.49923866261462707]
    - name: Medium
      type: triangle
      params: [0.25, 0.4590242637480197, 0.885408299216329]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1]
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
