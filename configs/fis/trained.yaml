format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release21-wide.yaml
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
    alone_weight: 1.0
    override_weight: 1.0
    batch: 32
  fitness: {name: normalised, start: 9.790919, best: 9.60695}
  training_scenarios: {count: 560, sha256: c3e2bd63587c5fe700df487ca652c8dfe30c6934390620cacb6f61241f721d64}
  alone_scenarios: [alone-00000.yaml, alone-00001.yaml, alone-00002.yaml, alone-00003.yaml, alone-00004.yaml, alone-00005.yaml,
    alone-00006.yaml, alone-00007.yaml, alone-00008.yaml, alone-00009.yaml, alone-00010.yaml, alone-00011.yaml, alone-00012.yaml,
    alone-00013.yaml, alone-00014.yaml, alone-00015.yaml, alone-00016.yaml, alone-00017.yaml, alone-00018.yaml, alone-00019.yaml,
    paper-head-on.yaml]
  config:
    file: null
    well_clear: true
    well_clear_fis_first: false
    fis_first: true
    fis_reference: desired
  validation:
    generation: 40
    encounters: 150
    nmac: 21
    nmac_without: 150
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 23
    median_extra_path_pct: 3.0986181412819827
    fitness: 6.298251512903149
  command: fisra train --scenarios configs/scenarios/train configs/scenarios/train-mixed configs/scenarios/train-recorded
    --validation configs/scenarios/validation configs/scenarios/validation-recorded --alone configs/scenarios/paper-head-on.yaml
    configs/scenarios/train-alone --start configs/fis/release21-wide.yaml --batch 32 --override-weight 1 --seed 1 --generations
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
      params: [-125.00035453187672, -82.04828591392983, -45.56620739387652, -18.56177681272097]
    - name: Ahead
      type: triangle
      params: [-3.20880719924335, 2.221736296598417, 26.18566482263873]
    - name: Right
      type: trapezoid
      params: [42.21295992097082, 60, 140.74449001052102, 278.90838882674484]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-198.85089707511068, -101.17500974568065, -90, 3.935852977461444]
    - name: Zero
      type: triangle
      params: [-136.33553813021456, 121.11926675433175, 128.34376685959867]
    - name: Positive
      type: trapezoid
      params: [-50.79286571194773, 64.27471648876163, 149.33852590388028, 187.87628431213832]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0509951194607017, -0.6286356968535338, -0.48550662402265843, -0.04688266257503078]
    - name: Zero
      type: triangle
      params: [-0.38640807160935076, -0.0991211219723084, 0.8026812416175682]
    - name: Right
      type: trapezoid
      params: [-0.025078431049695316, 0.315828498589887, 1.11069042653493, 1.1317511165869887]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Zero}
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
    then: {a_geom_sense: Zero}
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
      params: [-252.47612626646156, -158.7338608817529, -102.23629095936009, 0.34508595308814805]
    - name: Zero
      type: triangle
      params: [-90, -20.457718732119982, 51.79947237820429]
    - name: Positive
      type: trapezoid
      params: [-2.2049320261625454, 143.11201851051675, 168.90203435556816, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-87.95324734298066, -87.95324734298066, 209.5815887079002, 696.3796931942153]
    - name: Medium
      type: triangle
      params: [340.463708781421, 811.6289294591071, 1180.7341682468136]
    - name: High
      type: trapezoid
      params: [564.2375957269802, 818.1907621844925, 991.9430147856197, 1044.0397120533148]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.15682915963690763, 0.0670075678598398, 0.31793000662077897, 0.5600914467257702]
    - name: Medium
      type: triangle
      params: [0.3435469026384115, 0.4687065982819063, 0.7262488952739472]
    - name: High
      type: trapezoid
      params: [0.3088739409838816, 0.7406677018416499, 0.9561949944138655, 1.2216528712396137]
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
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Positive, d_h_m: Medium}
    then: {a_threat: High}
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
      params: [-1.2167543921148187, -0.7850038836899439, -0.5489665186255996, 0.057030864467290145]
    - name: Zero
      type: triangle
      params: [-0.3678399058851557, 0.49828104784695204, 0.6503795858537529]
    - name: Right
      type: trapezoid
      params: [0.4269196832133785, 0.7459266031056305, 0.8374946457348769, 0.971868183874878]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-226.2151478778161, -147.7733116724928, -120.0055754379373, 18.5437871512296]
    - name: Zero
      type: triangle
      params: [-25.540394250069575, 15.020511046720387, 95.06055317963126]
    - name: Positive
      type: trapezoid
      params: [-90.31747094994651, 39.23806597540741, 134.1349921377114, 180.20464839147212]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0769696820629828, -1, -0.16570855473311186, 0.15211570652813433]
    - name: Zero
      type: triangle
      params: [-0.4688289366335454, 0, 0.763971347869621]
    - name: Right
      type: trapezoid
      params: [0.0025918495541890803, 0.7674828094476798, 1.0244181211562493, 1.0244181211562493]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Right}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Zero, desired_turn_deg: Zero}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Positive}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Right, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Right, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Positive}
    then: {a_sense: Left}
- name: A3
  description: 'heading change: the sense, larger when close'
  inputs:
  - name: a_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1502684111163406, -0.8214563093429796, -0.8143367509028345, -0.0550617169304949]
    - name: Zero
      type: triangle
      params: [-0.807997753320594, -0.03236718388530582, 0.3933113551045143]
    - name: Right
      type: trapezoid
      params: [0.053230201474099306, 0.448125014361606, 0.648328933505215, 0.9415102982297683]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [83.18680278849101, 143.53579797673135, 255.6453863858606, 987.6797946663296]
    - name: Medium
      type: triangle
      params: [73.88858182910803, 794.8862258990904, 845.9974018628703]
    - name: High
      type: trapezoid
      params: [665.4326747764228, 1064.0660999696536, 1218.2695953121759, 1218.2695953121759]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90.19744327448383, -90.19744327448383, -63.275996280134926, -5.734482179122019]
    - name: Zero
      type: triangle
      params: [-38.530278461708704, 5.560309411864652, 67.82437596214989]
    - name: Right
      type: trapezoid
      params: [27.747562803733345, 82.65419203194526, 86.23191789987128, 94.84069461223186]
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
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: Medium}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Right, d_h_m: Medium}
    then: {dpsi_ca_deg: Zero}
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
      params: [0.04859642342143383, 0.19926320125167837, 0.28063270377164684, 0.582791857682389]
    - name: Medium
      type: triangle
      params: [0.25, 0.3750945323269588, 0.7954532821682359]
    - name: High
      type: trapezoid
      params: [0.315900833980928, 0.75, 1, 1.2185020814703458]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-75.35280594211102, -72.96777487751609, -25.016549143688593, -12.849319387992884]
    - name: Zero
      type: triangle
      params: [-24.88389679675633, 9.489388261799146, 14.37412802074365]
    - name: Positive
      type: trapezoid
      params: [-1.53660636276856, 1.5463431748837602, 46.86915850931095, 46.86915850931095]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-12.906460960460699, -9.386305242984013, -2.763543583365828, -2.3574141658155368]
    - name: Zero
      type: triangle
      params: [-4.19909105222749, -0.13367904692875904, 5.455611349462084]
    - name: Increase
      type: trapezoid
      params: [0.024825476477015718, 5, 7.6056555557849705, 9.215990744143037]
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
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: High, v_x_mps: Zero}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: High, v_x_mps: Positive}
    then: {dvx_ca_mps: Increase}
- name: B1
  description: move away vertically; co-altitude follows the target's side
  inputs:
  - name: d_v_m
    universe: [-300, 300]
    unit: m
    terms:
    - name: Above
      type: trapezoid
      params: [-353.62860731804415, -279.38430480217164, -6.698434849602108, 115.41148216186906]
    - name: Level
      type: triangle
      params: [-332.61794897759853, -40.12724229250886, 90.85512896771195]
    - name: Below
      type: trapezoid
      params: [13.455647411126137, 55.11744507612658, 298.3409705066264, 354.58588250272095]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-254.19414910558922, -204.71625031062115, -13.091274298523507, 7.059312521112135]
    - name: Zero
      type: triangle
      params: [-178.32381927039592, -46.888395227037066, 31.294413911274518]
    - name: Positive
      type: trapezoid
      params: [26.29491260125088, 105.6476052963859, 197.73035452181725, 232.92695848546657]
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
      params: [-0.6674101905902834, 0.32383967227472166, 0.3508162005721744]
    - name: Climb
      type: trapezoid
      params: [-0.049131980416681056, 0.5275747643618877, 0.8769446785866671, 0.8956048542656132]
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
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Negative}
    then: {b_sense: Zero}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Zero}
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
      params: [-23.52715001272872, 2.785227419432047, 15.798752791168706, 175.5239281773132]
    - name: Medium
      type: triangle
      params: [57.497386585230956, 170.41639900865238, 223.36101295936191]
    - name: High
      type: trapezoid
      params: [195.97559365734926, 207.94873328481575, 262.8483423466653, 318.56919816917787]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.27942989177614, -9.649373378347546, -2.8912396105134133, 1.2632475364939988]
    - name: Zero
      type: triangle
      params: [-2.4314812301908306, 0.16931475947780494, 1.7857898463294208]
    - name: Positive
      type: trapezoid
      params: [1.171831541060658, 5.1172709834345, 10.097195107781815, 16.198947422963233]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.010831213095633029, 0.15145179933570238, 0.25078616070986853, 0.5156612190979794]
    - name: Medium
      type: triangle
      params: [0.22297666393564777, 0.4970870277066529, 0.810659278492892]
    - name: High
      type: trapezoid
      params: [0.42660486276320153, 0.7830752894659572, 1.0171741123783207, 1.1507460216739587]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {b_threat: Medium}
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
      params: [-1.2254980409954939, -1.1612652389442675, -0.37843955582984545, -0.25702173964573316]
    - name: Zero
      type: triangle
      params: [-0.707583653846806, -0.24145016849493636, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0.2874122783050351, 0.4488452669878657, 0.6714905891804888, 0.8054676196106451]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03479881460213158, 0.12521292641636173, 0.19385618205249716, 0.5674533624135676]
    - name: Medium
      type: triangle
      params: [0.15888250103878743, 0.5248556537870317, 0.571958468978371]
    - name: High
      type: trapezoid
      params: [0.3461359439552805, 0.7561760284026395, 0.7561760284026395, 1.1225946671063691]
  outputs:
  - name: dh_ca_m
    universe: [-450, 450]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-449.3600375414955, -445.1796630181849, -324.0042262637888, -21.196044197018473]
    - name: Zero
      type: triangle
      params: [-225, 86.7500064451387, 457.70971798943623]
    - name: Up
      type: trapezoid
      params: [104.8931363170483, 246.19171393982225, 438.4669308260825, 479.7975407318774]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Up}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Low}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: Low}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: Medium}
    then: {dh_ca_m: Down}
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
      params: [-0.19994141558209966, 0.0319905560088408, 0.2892266496754688, 0.49638212006380467]
    - name: Medium
      type: triangle
      params: [0.03757774364715149, 0.5225006904785977, 0.75]
    - name: High
      type: trapezoid
      params: [0.5663841247108929, 0.7895076462515398, 1.029761884503713, 1.099516944433966]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.431834251431345, -9.93464580186447, -5.65299165960543, 1.6565449064120976]
    - name: Zero
      type: triangle
      params: [-5.422228412009896, 3.8208493710540736, 3.8208493710540736]
    - name: Positive
      type: trapezoid
      params: [0.389117231093617, 3.2389766655237815, 12.74381951460799, 14.759877079268552]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-3.4949337284260307, -3.132035596866003, -1.511608451244312, 0.2225394506088127]
    - name: Zero
      type: triangle
      params: [-3.3532762669679586, 0.034704013630935726, 2.655753277807078]
    - name: Increase
      type: trapezoid
      params: [0.7634411946608805, 3.3490380200789613, 5.303334607289778, 6.333779039027409]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Low, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Negative}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Increase}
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
      params: [-280.2366769309318, -39.703933774868986, 550.2103554067725, 600]
    - name: Medium
      type: triangle
      params: [318.87595877959626, 823.0067090944192, 874.8668432504601]
    - name: High
      type: trapezoid
      params: [637.8018282521396, 832.2212507143923, 1220.6051494225878, 1374.849018643801]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-71.4297652073153, -63.27437906763421, -25.090506539733013, 35.17142512800667]
    - name: Zero
      type: triangle
      params: [6.799938780102775, 11.653369021805723, 45.10337063121044]
    - name: Positive
      type: trapezoid
      params: [0, 20.81432073063637, 57.25727895071319, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.2541537871036903, 0.07928377442426315, 0.23586453787996683, 0.5629935096374459]
    - name: Medium
      type: triangle
      params: [0.2638968360015306, 0.47080365661821416, 0.75]
    - name: High
      type: trapezoid
      params: [0.5553247748995087, 0.6605331016501764, 0.9321905262910843, 1.3780075715864655]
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
    then: {c_h_urgency: High}
  - if: {d_h_m: High, v_x_mps: Zero}
    then: {c_h_urgency: Low}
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
      params: [0, 33.66569251760827, 76.40076370055702, 123.74537892701692]
    - name: Medium
      type: triangle
      params: [57.9548845738982, 145.82814321799245, 210.36308647074168]
    - name: High
      type: trapezoid
      params: [201.99602970623584, 225, 225, 328.5225223051282]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.414845483863013, -10.264349436331814, -7.885180707695885, -0.23867719123012432]
    - name: Zero
      type: triangle
      params: [-3.7128461068977816, -0.6377209381018974, 2.5525628794894524]
    - name: Positive
      type: trapezoid
      params: [0.530902551788865, 4.630926490757684, 9.663930914861146, 11.538285930374208]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.07640267043392315, 0.28924616557637417, 0.4366684998594505, 0.5065455533066524]
    - name: Medium
      type: triangle
      params: [0.3594720947271878, 0.7217443515029118, 0.7362178988279272]
    - name: High
      type: trapezoid
      params: [0.5451384058611651, 0.700907245126154, 0.9285482581870474, 1.1042598073874146]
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
    then: {c_v_dominance: High}
- name: C3
  description: W_h, the horizontal weight; W_v = 1 - W_h
  inputs:
  - name: c_h_urgency
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10165359637356383, -0.03871946667738812, 0.33650385915733877, 0.5897695717979524]
    - name: Medium
      type: triangle
      params: [0.25289811345783914, 0.47267959250713626, 0.8625327982787945]
    - name: High
      type: trapezoid
      params: [0.5192380998295791, 0.6959008048048003, 0.8251936596407548, 1.3286603297920845]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0.023602486517265285, 0.023602486517265285, 0.3369670703366307, 0.3831320488860449]
    - name: Medium
      type: triangle
      params: [0.3947001318200894, 0.4720603758137342, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.4491017571702725, 0.6076618833534703, 0.8425505703727169, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 0.3]
    default: 0.15
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03205109160071309, 0.016545988826003204, 0.057331983867298014, 0.12691253650999448]
    - name: Medium
      type: triangle
      params: [0.04599902915412651, 0.1377072791244059, 0.2747443404815444]
    - name: High
      type: trapezoid
      params: [0.16488953671231202, 0.2218005656450563, 0.3006152038297825, 0.31118858560294693]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Medium}
