format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release4.yaml
  seed: 1
  generations: 40
  selected_generation: 35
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
  fitness: {name: normalised, start: 25.902587, best: 7.642333}
  training_scenarios: {count: 560, sha256: c3e2bd63587c5fe700df487ca652c8dfe30c6934390620cacb6f61241f721d64}
  alone_scenarios: [alone-00000.yaml, alone-00001.yaml, alone-00002.yaml, alone-00003.yaml, alone-00004.yaml, alone-00005.yaml,
    alone-00006.yaml, alone-00007.yaml, alone-00008.yaml, alone-00009.yaml, alone-00010.yaml, alone-00011.yaml, alone-00012.yaml,
    alone-00013.yaml, alone-00014.yaml, alone-00015.yaml, alone-00016.yaml, alone-00017.yaml, alone-00018.yaml, alone-00019.yaml,
    paper-head-on.yaml]
  config:
    file: null
    well_clear: true
    well_clear_fis_first: false
    fis_first: false
  validation:
    generation: 35
    encounters: 150
    nmac: 21
    nmac_without: 150
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 23
    median_extra_path_pct: 2.211091412341486
    fitness: 4.630464411006912
  command: fisra train --scenarios configs/scenarios/train configs/scenarios/train-mixed configs/scenarios/train-recorded
    --validation configs/scenarios/validation configs/scenarios/validation-recorded --alone configs/scenarios/paper-head-on.yaml
    configs/scenarios/train-alone --start configs/fis/release4.yaml --batch 32 --seed 1 --generations 40 --population 24 --workers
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
      params: [-180.88882531459294, -144.23603850128956, -21.903031707940748, 5.013577831440212]
    - name: Ahead
      type: triangle
      params: [-52.279544222444116, 5.101419252352619, 26.18566482263873]
    - name: Right
      type: trapezoid
      params: [13.566874322539869, 26.0531181469521, 192.49909398122193, 224.80714994342935]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-174.93355289124565, -137.11673095388863, -55.15610560808968, -3.5813202289682096]
    - name: Zero
      type: triangle
      params: [-136.33553813021456, 59.7622182409599, 116.62755498062475]
    - name: Positive
      type: trapezoid
      params: [-68.43663445182207, 67.9475732032513, 161.57851227796706, 201.43228309478422]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-0.9880203451135916, -0.8034683759189317, -0.5, 0.038924975315158]
    - name: Zero
      type: triangle
      params: [-0.45153307993167224, 0, 0.48093272157579625]
    - name: Right
      type: trapezoid
      params: [0, 0.1438897458192995, 1.080013172635078, 1.1556414707208256]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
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
      params: [-252.47612626646156, -180, -102.23629095936009, 9.102401684208628]
    - name: Zero
      type: triangle
      params: [-90, -20.457718732119982, 5.17276997017661]
    - name: Positive
      type: trapezoid
      params: [-58.046142731202465, 99.74015922248006, 180, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-20.045907762734146, 27.186318119475715, 347.5439774870407, 658.6244008867433]
    - name: Medium
      type: triangle
      params: [370.6556038236088, 652.0468530109355, 926.0956722778104]
    - name: High
      type: trapezoid
      params: [595.2091382006557, 958.1134964072196, 991.9430147856197, 1068.8496527729458]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.11237770614063045, 0.01861005809826425, 0.3124265876586546, 0.5]
    - name: Medium
      type: triangle
      params: [0.34805502994340365, 0.4687065982819063, 0.8634414657530038]
    - name: High
      type: trapezoid
      params: [0.39699661451849005, 0.7639739618149501, 0.9874860061345165, 1.174743788873086]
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
    then: {a_threat: Medium}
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
      params: [-1.1383723974548676, -1, -0.9417133751490484, -0.034051061136456694]
    - name: Zero
      type: triangle
      params: [-0.5, 0.20143923602436842, 0.3642387962233151]
    - name: Right
      type: trapezoid
      params: [-0.12977912485552479, 0.6287653953154919, 1.0230613752048934, 1.0230613752048934]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-226.2151478778161, -180, -156.44726250432126, 15.544852564656903]
    - name: Zero
      type: triangle
      params: [-59.966397204927304, 3.91802430737254, 130.50926523368526]
    - name: Positive
      type: trapezoid
      params: [-90.31747094994651, 95.02359591733043, 169.2363739374898, 189.88346480567603]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.142011271169584, -1, -0.5, 0.14338318551542398]
    - name: Zero
      type: triangle
      params: [-0.4482393272202089, 0, 0.5637586196576052]
    - name: Right
      type: trapezoid
      params: [0.0025918495541890803, 0.7071298982014143, 1.1487799994769503, 1.1835854700148225]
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
      params: [-1.0664938510616906, -1, -0.5682844511317287, -0.0550617169304949]
    - name: Zero
      type: triangle
      params: [-0.7690283090097414, -0.11521065020247526, 0.10399610786740118]
    - name: Right
      type: trapezoid
      params: [0.1551702641265651, 0.34332732819859646, 0.7490842929489412, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [19.301384039641185, 135.14639390046966, 324.74157234930277, 740.3306333958968]
    - name: Medium
      type: triangle
      params: [374.3243724670764, 641.5817399224807, 816.8089450507724]
    - name: High
      type: trapezoid
      params: [562.0690228462389, 954.478800608919, 1200, 1211.0413288983218]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-98.50110466842877, -88.99190492120717, -64.2222097871431, 0]
    - name: Zero
      type: triangle
      params: [-50.35014617689477, -14.174932407373973, 59.77595308159489]
    - name: Right
      type: trapezoid
      params: [0, 49.91112160060083, 82.65419203194526, 100.76465320529707]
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
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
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
      params: [0, 0.17402395206819513, 0.1883934734538809, 0.5759963115052507]
    - name: Medium
      type: triangle
      params: [0.2607639027522346, 0.4286291795206653, 0.8642628983357151]
    - name: High
      type: trapezoid
      params: [0.4394103848627865, 0.75, 0.9360746101329972, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-79.5959541420544, -62.55371384964761, -25.65097742287045, -12.849319387992884]
    - name: Zero
      type: triangle
      params: [-10.192863386979566, 1.2863161331073507, 2.5312666853021346]
    - name: Positive
      type: trapezoid
      params: [-3.230935086521755, 10.066749119173732, 49.32402766082793, 51.72807592708969]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-11.266571382585877, -10.143732147894859, -3.2739841128076423, -0.42699567762250257]
    - name: Zero
      type: triangle
      params: [-5.8475296437039805, 1.5997977457957155, 7.548764082690914]
    - name: Increase
      type: trapezoid
      params: [0.5028609534069389, 5, 9.78522822479151, 10.413210817786595]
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
    then: {dvx_ca_mps: Increase}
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
      params: [-353.62860731804415, -300, -85.95289191434892, 119.00333926310529]
    - name: Level
      type: triangle
      params: [-130.717319919361, 0, 72.33798350342886]
    - name: Below
      type: trapezoid
      params: [16.14095295837283, 66.28396849292227, 300, 350.7563169508124]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-241.23862666179915, -224.11085342727375, -40.4265811969355, 0]
    - name: Zero
      type: triangle
      params: [-159.33350610785055, -44.18930297926658, 46.218149215569994]
    - name: Positive
      type: trapezoid
      params: [8.201396796076025, 50, 194.53319401099705, 216.46347924273329]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.2967274327852458, -1, -0.5, -0.08980290566921852]
    - name: Zero
      type: triangle
      params: [-0.7852814244478805, 0.332090551944904, 0.7317883661823503]
    - name: Climb
      type: trapezoid
      params: [-0.2139615058435569, 0.4432113355602039, 0.6434761757770867, 1.0875412234859425]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Zero}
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
      params: [-1.3008543416325562, 24.89856376604959, 45.399376395584355, 150]
    - name: Medium
      type: triangle
      params: [79.96970855290147, 163.68526056768886, 225]
    - name: High
      type: trapezoid
      params: [163.2057731942211, 233.0470291010007, 288.3749342459556, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.703981189964203, -10.703981189964203, -2.309461521189792, -0.15503603233908422]
    - name: Zero
      type: triangle
      params: [-3, -0.9308839680732933, 2.681261569159993]
    - name: Positive
      type: trapezoid
      params: [2.213277620559355, 2.4579205895103238, 8.557101366616234, 14.20844069999295]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.08147928103776059, 0.4406847296321158, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5253128551256644, 0.8846510590405048]
    - name: High
      type: trapezoid
      params: [0.4012866791982298, 0.7361874631648861, 0.9562884060953992, 1.0936819032282195]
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
    then: {b_threat: High}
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
      params: [-1.032771806325188, -1, -0.37843955582984545, -0.22685497197688573]
    - name: Zero
      type: triangle
      params: [-0.27335705519284015, 0.00118383835696486, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0.22933683251390907, 0.4950857859100042, 0.4950857859100042, 0.8416515609819232]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.13479376472868262, 0.008130292728341551, 0.2688660511085428, 0.48928331919658963]
    - name: Medium
      type: triangle
      params: [0.15645551208631875, 0.5, 0.5628410650322848]
    - name: High
      type: trapezoid
      params: [0.4194728814870312, 0.8226022368442153, 0.8226022368442153, 1.1225946671063691]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-148.39322100606162, -146.31492642644844, -66.8881640065939, -7.863461978185518]
    - name: Zero
      type: triangle
      params: [-75, 44.38816233133795, 79.52463497680331]
    - name: Up
      type: trapezoid
      params: [49.900481599187685, 88.34344152755396, 133.71281096562913, 163.86415451817678]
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
      params: [-0.2387297621655698, 0.01130553354396618, 0.21489975523186045, 0.44678771654771215]
    - name: Medium
      type: triangle
      params: [0.1906794470959728, 0.5569394708939492, 0.7892291896535879]
    - name: High
      type: trapezoid
      params: [0.5663841247108929, 0.7371747996471083, 0.9865164686590912, 1.076979918279658]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.736441314248372, -11.528419155345478, -5.564063059203537, 0]
    - name: Zero
      type: triangle
      params: [-5.422228412009896, -0.7833439089881211, 3.8208493710540736]
    - name: Positive
      type: trapezoid
      params: [0, 0, 11.045925009440673, 13.306306928258099]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-3.5688175151847656, -2.997296415538737, -2.5, 0]
    - name: Zero
      type: triangle
      params: [-2.2085278319785555, -0.38554565994244366, 2.4082714645500523]
    - name: Increase
      type: trapezoid
      params: [0.7634411946608805, 2.8441895256600325, 5.16032129589139, 5.389459406311369]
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
    then: {dvz_ca_mps: Decrease}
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
      params: [-105.87879410141718, 6.169729853157812, 310.493559392417, 648.5458488073236]
    - name: Medium
      type: triangle
      params: [328.221032996592, 810.5368204025013, 877.4155736133529]
    - name: High
      type: trapezoid
      params: [615.2260188266459, 828.3414944036205, 1178.6265383159543, 1283.6406893292665]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-76.70480010314822, -60, -19.074031821531904, 45.36622950391288]
    - name: Zero
      type: triangle
      params: [-8.558614935140458, 1.7289445566842652, 36.71649104246512]
    - name: Positive
      type: trapezoid
      params: [-10.077443714173, 10.980798012223374, 59.66077916182632, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.0017896915889317163, 0.10551802035720534, 0.29434819781004845, 0.6280752483249411]
    - name: Medium
      type: triangle
      params: [0.27923828681488727, 0.4537460951031347, 0.722789678666166]
    - name: High
      type: trapezoid
      params: [0.6030903015980256, 0.6433493931823362, 0.9743058175013969, 1.1541663397795188]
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
    then: {c_h_urgency: Medium}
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
      params: [0, 0, 72.51270742109192, 173.43427083500737]
    - name: Medium
      type: triangle
      params: [24.457939597422815, 150, 215.86957646862587]
    - name: High
      type: trapezoid
      params: [204.54863153631283, 225, 250.21366878274046, 321.3255227839652]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.03959472331884, -10.03959472331884, -8.11614641393473, -0.9576107254592814]
    - name: Zero
      type: triangle
      params: [-4.740328963245457, 1.626477144611945, 1.7402016258217485]
    - name: Positive
      type: trapezoid
      params: [0, 3.815463245378842, 10, 11.173863856418457]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.07640267043392315, 0.0012116601412660332, 0.3845652204710752, 0.5]
    - name: Medium
      type: triangle
      params: [0.2192179349831229, 0.5571297186983362, 0.7264858193038025]
    - name: High
      type: trapezoid
      params: [0.47333302778748954, 0.7429023138455733, 0.8861101751951383, 1.0480414638464668]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {c_v_dominance: Medium}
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
    then: {c_v_dominance: Low}
- name: C3
  description: W_h, the horizontal weight; W_v = 1 - W_h
  inputs:
  - name: c_h_urgency
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10165359637356383, -0.03871946667738812, 0.331746734121248, 0.5569352214780351]
    - name: Medium
      type: triangle
      params: [0.20580100209860225, 0.5067528459829994, 0.8889331408565437]
    - name: High
      type: trapezoid
      params: [0.5192380998295791, 0.7880345052241969, 1, 1.4259945718281202]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.019364375893109582, 0.07776037099764005, 0.2590714430546025, 0.4538368311910377]
    - name: Medium
      type: triangle
      params: [0.43052502475875315, 0.48620882816064587, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.4859722496738809, 0.512549101459678, 0.8425505703727169, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10683697200237696, 0.13325333914697662, 0.25, 0.49847732522925414]
    - name: Medium
      type: triangle
      params: [0.2901898876935523, 0.4590242637480197, 0.9414624773994934]
    - name: High
      type: trapezoid
      params: [0.5711254832310307, 0.7799557392154812, 0.9225025438868608, 1]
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
