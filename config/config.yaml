# wingstore pipeline: every study behind the paper's figures, Table 1 and the paper's
# claims, and every figure drawn from them.  config/README.md documents each key.
# Studies are declarative: a base case (docs/case.md), an analysis and sweep axes (any
# case key path).  Choices where the paper is silent are made here, once, and marked
# CHOICE; they go into the figures' captions and the data's attributes (the study's
# definition travels in every result file).
#
# YAML note: Snakemake reads this file as YAML 1.1, so write exponents with a sign
# (9.77e+6, not 9.77e6).

# Points per solve job.  A job's start-up (Python, numpy, scipy, xarray: about 1 s) is
# paid per job, and a flutter point takes about 25 ms in a chunk (docs/scaling.md), so a
# chunk of 200 flutter points is about 5 s of work: most studies are one job, and the 29
# studies keep two cores busy side by side; a meeting point (a search over the sweep, solved
# side by side with the chunk's other points) is about 0.5 s.  On a cluster, larger chunks
# still (docs/scaling.md).
chunk_size: 200

# CHOICE: the paper's AR 6.16 tip-weight wing (Goland & Luke 1948) has no public data
# (docs/validation.md section 2).  STAND-IN: the Goland wing with semispan 5.633 m
# (AR = 2 l / c = 6.16) and a tip store of 0.2 wing masses, K = 0.1 c.
# CHOICE: wing stores of Figs. 6-8 and 11-14: c.g. 0.3 c aft of the elastic axis,
# K = 0.1 c (a store behind the axis lowers the flutter speed: Runyan & Sewall).
# CHOICE: static figures: theta_0 = 1 deg, gravity 9.80665 m/s^2 (store weights on).
# CHOICE: equivalent plate t/c = 0.10, nu = 0.3 (docs/theory.md section 3); R enters
# only as R (t/c)^2.  Where the paper's "R = 100 lowers V_F by more than 12 %" is shown,
# the stand-in also runs at t/c = 0.29: the smallest t/c on a 0.01 grid at which that
# holds with the box warping stiffness (study claim_2b_warping finds 0.286; a test checks).
# CHOICE: warping restraint (Figs. 9-10, Table 1's stand-in rows) with the closed-box
# warping stiffness (docs/theory.md section 3); study warping_effect sets it beside the
# solid plate's EI c^2/12 and no warping restraint.
# CHOICE: swept strip theory: Barmby, Cunningham & Garrick's form (aero.strip_theory:
# bcg, docs/theory.md section 7); the claim studies try the other published forms.
# CHOICE: the doublet-lattice studies (*_dlm, and Table 1's aero.unsteady axis: the
# lifting-surface aerodynamics of docs/theory.md section 7b beside the paper's strip
# theory) use 8 x 24 boxes on the half wing, Mach 0: box aspect ratio 1.1 on the Goland
# wing, 0.9 % below 16 x 48 in V_F (docs/validation.md section 12).  The lattice is an
# axis of one value, so that config/ci.yaml can coarsen it.  Every sweep angle is a new
# lattice (its cost: docs/scaling.md), so the DLM sweep study takes 10 deg steps;
# the pipeline shares the lattices between jobs in cache/dlm (WINGSTORE_DLM_CACHE).

studies:
  fig02_goland:
    analysis: divergence
    chunk_size: 200
    base: &goland
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6}
    axes:
      wing.sweep: {start: -50, stop: 10, num: 25}
      wing.shear_ratio: [0, 100, 1000]
  fig02_tip_weight_stand_in:
    analysis: divergence
    chunk_size: 200
    base: &stand_in_clean
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6}
    axes:
      wing.sweep: {start: -50, stop: 10, num: 25}
      wing.shear_ratio: [0, 100, 1000]
  fig03_tip_store_mass:
    analysis: static
    chunk_size: 200
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      tip_store: {mass_ratio: 0.0, offset: 0.0, gyration: 0.1}
    axes:
      wing.sweep: [-30, 0, 15]
      tip_store.mass_ratio: [0.0, 0.5, 1.0]
    options: {pressure_ratio: 0.7}
  fig04_tip_store_offset:
    analysis: static
    chunk_size: 200
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      tip_store: {mass_ratio: 0.5, offset: 0.0, gyration: 0.1}
    axes:
      wing.sweep: [-30, 0, 15]
      tip_store.offset: [-0.2, 0.0, 0.2]
    options: {pressure_ratio: 0.7}
  fig05_wing_store_position:
    analysis: static
    chunk_size: 200
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      stores: [{mass_ratio: 0.5, position: 0.5, offset: 0.0, gyration: 0.1}]
    axes:
      wing.sweep: [-30, 0, 15]
      stores[0].position: [0.25, 0.5, 0.75]
    options: {pressure_ratio: 0.7}
  fig06_shear_flexibility:
    analysis: modes
    chunk_size: 200
    base:
      <<: *goland
      stores: [{mass_ratio: 0.0, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      wing.shear_ratio: [0, 10, 30, 100, 300, 1000]
      stores[0].mass_ratio: [0.0, 0.5]
  fig07_store_mass:
    analysis: modes
    chunk_size: 200
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      stores: [{mass_ratio: 0.0, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      stores[0].mass_ratio: {start: 0.0, stop: 1.0, num: 11}
      stores[0].position: [0.25, 0.5, 0.75]
  fig08_tip_mass_and_store_position:
    analysis: modes
    chunk_size: 200
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      stores: [{mass_ratio: 0.5, position: 0.5, offset: 0.3, gyration: 0.1}]
      tip_store: {mass_ratio: 0.0, offset: 0.0, gyration: 0.1}
    axes:
      stores[0].position: {start: 0.0, stop: 1.0, num: 21}
      tip_store.mass_ratio: [0.0, 0.1, 0.3, 1.0]
  fig09_vg_tip_weight:
    analysis: vg
    base: &stand_in
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, warping: true}
      tip_store: {mass_ratio: 0.2, offset: 0.0, gyration: 0.1}
    axes:
      wing.shear_ratio: [0, 100]
      wing.plate_thickness_ratio: [0.1, 0.29]
    options: {speeds: {start: 5, stop: 400, num: 80}, roots: 4}
  fig10_tip_weight_offset:
    analysis: flutter
    base: *stand_in
    axes:
      tip_store.offset: {start: -0.1, stop: 0.5, num: 13}
      wing.shear_ratio: [0, 100]
      wing.plate_thickness_ratio: [0.1, 0.29]
  fig11_12_sweep:
    analysis: flutter
    base: &goland_store
      <<: *goland
      stores: [{mass_ratio: 0.0, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      wing.sweep: {start: -60, stop: 60, num: 25}
      stores[0].mass_ratio: [0.0, 0.7]
      wing.shear_ratio: [0, 100]
  fig11_meeting:
    analysis: meeting
    base: *goland_store
    axes:
      stores[0].mass_ratio: [0.0, 0.7]
      wing.shear_ratio: [0, 100]
    options: {divergence: dynamic, sweep_range: [-65, -25]}
  fig11_meeting_static:
    analysis: meeting
    base: *goland_store
    axes:
      stores[0].mass_ratio: [0.0, 0.7]
      wing.shear_ratio: [0, 100]
    options: {divergence: static, sweep_range: [-65, -25]}
  fig11_12_sweep_dlm:
    analysis: flutter
    base:
      <<: *goland_store
      aero: {unsteady: dlm}
    axes:
      wing.sweep: {start: -60, stop: 60, num: 13}
      stores[0].mass_ratio: [0.0, 0.7]
      wing.shear_ratio: [0, 100]
      aero.panels_chordwise: [8]
      aero.panels_spanwise: [24]
  fig13_14_store_position:
    analysis: flutter
    base: &goland_store_position
      <<: *goland
      stores: [{mass_ratio: 0.1, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      stores[0].position: {start: 0.0, stop: 1.0, num: 21}
      stores[0].mass_ratio: [0.1, 0.3, 0.7]
      wing.shear_ratio: [0, 100]
  fig13_14_store_position_dlm:
    analysis: flutter
    chunk_size: 200  # one planform: one job, one lattice
    base:
      <<: *goland_store_position
      aero: {unsteady: dlm}
    axes:
      stores[0].position: {start: 0.0, stop: 1.0, num: 21}
      stores[0].mass_ratio: [0.1, 0.3, 0.7]
      wing.shear_ratio: [0, 100]
      aero.panels_chordwise: [8]
      aero.panels_spanwise: [24]
  table1_goland:
    analysis: flutter
    base: *goland
    axes:
      solver.terms: [4, 7]
      aero.unsteady: [strip, dlm]
      aero.panels_chordwise: [8]
      aero.panels_spanwise: [24]
  table1_stand_in:
    analysis: flutter
    base: *stand_in
    axes:
      tip_store.offset: [0.0, 0.1]
      solver.terms: [4, 7]
      wing.shear_ratio: [0, 100]
      wing.plate_thickness_ratio: [0.1, 0.29]
  # --- the claims of the paper that do not come out at the defaults: each over the
  # --- unstated parameters that could explain it (docs/validation.md section 8)
  warping_effect:
    analysis: flutter
    base: *stand_in
    axes:
      wing.warping: [false, true]
      wing.warping_stiffness: [box, plate]
      wing.shear_ratio: [0, 100]
  warping_effect_modes:
    analysis: modes
    chunk_size: 200
    base: *stand_in
    axes:
      wing.warping: [false, true]
      wing.warping_stiffness: [box, plate]
    options: {count: 4}
  claim_2b_warping:
    analysis: flutter
    base: *stand_in
    axes:
      wing.warping_stiffness: [box, plate]
      wing.shear_ratio: {start: 0, stop: 1500, num: 31}
  claim_2b_no_warping:
    analysis: flutter
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6}
      tip_store: {mass_ratio: 0.2, offset: 0.0, gyration: 0.1}
    axes:
      wing.shear_ratio: {start: 0, stop: 1500, num: 31}
  claim_5c_store_cg:
    analysis: modes
    chunk_size: 400
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      stores: [{mass_ratio: 0.5, position: 0.5, offset: 0.3, gyration: 0.1}]
      tip_store: {mass_ratio: 0.0, offset: 0.0, gyration: 0.1}
    axes:
      stores[0].position: {start: 0.0, stop: 1.0, num: 41}
      tip_store.mass_ratio: [0.0, 0.1, 0.3, 1.0]
      stores[0].offset: [0.0, 0.3]
  claim_7_tip_weight:
    analysis: flutter
    base: *stand_in
    axes:
      tip_store.mass_ratio: [0.1, 0.2, 0.5, 1.0, 2.0]
      tip_store.gyration: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5]
  claim_8a_store_cg:
    analysis: flutter
    base:
      <<: *goland
      stores: [{mass_ratio: 0.7, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      wing.sweep: [-30, 0, 30, 45, 60]
      stores[0].offset: [-0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
      stores[0].gyration: [0.1, 0.3]
      wing.store_pitch: [consistent, eq7]
  claim_8a_strip_theory:
    analysis: flutter
    base: *goland_store
    axes:
      wing.sweep: [-30, 0, 30, 45, 60]
      stores[0].mass_ratio: [0.0, 0.7]
      aero.strip_theory: [bcg, bcg-no-moment, circulatory, full]
  claim_8b_dynamic:
    analysis: meeting
    base: *goland_store
    axes:
      aero.strip_theory: [bcg, bcg-no-moment, circulatory, full]
      stores[0].mass_ratio: [0.0, 0.7]
      wing.store_pitch: [consistent, eq7]
    options: {divergence: dynamic, sweep_range: [-65, -25]}
  claim_8b_static:
    analysis: meeting
    base: *goland_store
    axes:
      aero.strip_theory: [bcg, bcg-no-moment, circulatory, full]
      stores[0].mass_ratio: [0.0, 0.7]
      wing.store_pitch: [consistent, eq7]
    options: {divergence: static, sweep_range: [-65, -25]}
  claim_8c_vg:
    analysis: vg
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, sweep: -45}
    axes:
      aero.strip_theory: [bcg, full]
    options: {speeds: {start: 5, stop: 300, num: 60}, roots: 3}

# Figures, declared: each reads gathered studies; captions state the choices they rest on
# (config/README.md: layers, lines, select, where, end_at, kinds).
plots:
  fig02:
    title: "Fig. 2: divergence pressure vs sweep"
    caption: "Normal divergence pressure (Eq. 18, lift slope 2 pi AR/(AR + 4 cos L)) vs sweep for several R. Goland wing (AR 6.67) and a STAND-IN for Goland & Luke's AR 6.16 tip-weight wing (Goland wing, semispan 5.633 m; the real wing's data are not public). R enters as R (t/c)^2 with t/c = 0.10 (chosen)."
    xlim: [-50, 10]
    ylim: [0, 2.5]
    ylabel: "(q_n)_div [10^5 N/m^2]"
    layers:
      - {study: fig02_goland, x: sweep, y: divergence_pressure, scale: 1.0e-5, lines: [shear_ratio], label: "AR 6.67 Goland", color: "#0072B2"}
      - {study: fig02_tip_weight_stand_in, x: sweep, y: divergence_pressure, scale: 1.0e-5, lines: [shear_ratio], label: "AR 6.16 stand-in", color: "#D55E00"}
  fig03:
    title: "Fig. 3: effective angle of attack, tip-store mass"
    caption: "theta_eff/theta_0 along the span, R = 100 (t/c = 0.10), q_n = 0.7 (q_n)_div, for several sweeps and tip-store masses mu_T. STAND-IN AR 6.16 wing; tip store K = 0.1 c on the elastic axis; theta_0 = 1 deg, store weights on (g = 9.80665 m/s^2)."
    xlim: [0, 1]
    layers:
      - {study: fig03_tip_store_mass, x: eta, y: theta_eff_ratio, lines: [sweep, tip_store_mass_ratio]}
  fig04:
    title: "Fig. 4: effective angle of attack, tip-store c.g."
    caption: "theta_eff/theta_0 along the span, R = 100 (t/c = 0.10), q_n = 0.7 (q_n)_div, for several sweeps and tip-store c.g. offsets xi_T (mu_T = 0.5, K = 0.1 c). STAND-IN AR 6.16 wing; theta_0 = 1 deg, store weights on."
    xlim: [0, 1]
    layers:
      - {study: fig04_tip_store_offset, x: eta, y: theta_eff_ratio, lines: [sweep, tip_store_offset]}
  fig05:
    title: "Fig. 5: effective angle of attack, wing-store position"
    caption: "theta_eff/theta_0 along the span, R = 100 (t/c = 0.10), q_n = 0.7 (q_n)_div, for several sweeps and wing-store positions eta_w (mu_w = 0.5, store c.g. on the elastic axis, K = 0.1 c). STAND-IN AR 6.16 wing; theta_0 = 1 deg, store weights on."
    xlim: [0, 1]
    layers:
      - {study: fig05_wing_store_position, x: eta, y: theta_eff_ratio, lines: [sweep, store0_position]}
  fig06:
    title: "Fig. 6: natural frequencies vs R"
    caption: "The four lowest natural frequencies vs R = E/G', Goland wing, clean and with a mid-span store (mu_w = 0.5, c.g. 0.3 c aft, K = 0.1 c: chosen); t/c = 0.10. Modes by number: on the clean wing at R -> 0 they are 1st bending, 1st torsion, 2nd torsion (27 % bending strain energy, often called 2nd bending) and 2nd bending; with the store all but the first are coupled. n = 7 with kink functions at the store (docs/theory.md sec. 4): the frequencies change by less than 0.1 % when n is doubled."
    xscale: symlog
    layers:
      - {study: fig06_shear_flexibility, x: shear_ratio, y: frequency, select: {mode: [1, 2, 3, 4]}, lines: [mode, store0_mass_ratio]}
  fig07:
    title: "Fig. 7: natural frequencies vs store mass"
    caption: "The four frequencies vs store mass mu_w for three store positions, Goland wing, R = 100 (t/c = 0.10); store c.g. 0.3 c aft, K = 0.1 c (chosen). Curves follow the ascending-order branches, named by their character at mu_w = 0."
    kind: branches
    layers:
      - {study: fig07_store_mass, x: store0_mass_ratio, labels: [1st bending, 1st torsion, 2nd torsion, 2nd bending], lines: [store0_position]}
  fig08:
    title: "Fig. 8: bending frequencies vs store position"
    caption: "1st/2nd bending frequencies vs wing-store position eta_w for several tip-store masses mu_T; Goland wing, R = 100 (t/c = 0.10), mu_w = 0.5 (c.g. 0.3 c aft, K = 0.1 c; tip store on the axis, K = 0.1 c: chosen). Curves follow the ascending-order branches that are 1st/2nd bending with the store at the root (eta_w = 0)."
    kind: branches
    layers:
      - {study: fig08_tip_mass_and_store_position, x: store0_position, labels: [1st bending, 2nd bending], lines: [tip_store_mass_ratio]}
  fig09:
    title: "Fig. 9: V-f and V-g of the tip-weight stand-in"
    caption: "Frequency and damping of the four lowest p-k roots vs lambda = V/(b w_alpha), R -> 0 and R = 100 at t/c = 0.10 (chosen) and at t/c = 0.29 (where R = 100 costs the stand-in 12 % of V_F), warping restraint on (closed-box warping stiffness), e_T = 0 (case I). STAND-IN for the AR 6.16 tip-weight wing (Goland wing, semispan 5.633 m, tip store 0.2 wing masses on the elastic axis, K = 0.1 c). w_alpha = (pi/2l) sqrt(GJ/I_alpha) = 94.3 rad/s, the uncoupled torsion frequency (chosen: the paper does not define w_alpha; docs/theory.md sec. 10)."
    kind: vg
    layers:
      - {study: fig09_vg_tip_weight, x: speed_parameter, select: {shear_ratio: 0, plate_thickness_ratio: 0.1}, label: "R → 0"}
      - {study: fig09_vg_tip_weight, x: speed_parameter, select: {shear_ratio: 100}, lines: [plate_thickness_ratio], label: "R = 100"}
  fig10:
    title: "Fig. 10: flutter speed parameter vs tip-weight c.g."
    caption: "Flutter speed parameter lambda_F = V_F/(b w_alpha) vs tip-weight c.g. offset e_T, R -> 0 and R = 100 at t/c = 0.10 (chosen) and 0.29, warping restraint on (closed box). STAND-IN for the AR 6.16 tip-weight wing (Goland wing, semispan 5.633 m, tip store 0.2 wing masses, K = 0.1 c). w_alpha = (pi/2l) sqrt(GJ/I_alpha) = 94.3 rad/s (chosen; docs/theory.md sec. 10)."
    xlim: [-0.1, 0.5]
    layers:
      - {study: fig10_tip_weight_offset, x: tip_store_offset, y: flutter_speed_parameter, where: critical, select: {shear_ratio: 0, plate_thickness_ratio: 0.1}, label: "R → 0", color: "#000000"}
      - {study: fig10_tip_weight_offset, x: tip_store_offset, y: flutter_speed_parameter, where: critical, select: {shear_ratio: 100}, lines: [plate_thickness_ratio], label: "R = 100"}
  fig11:
    title: "Fig. 11: flutter and divergence speeds vs sweep"
    caption: "Flutter speed vs sweep, Goland wing, clean and with a 0.7 store at mid-span (c.g. 0.3 c aft, K = 0.1 c: chosen), R -> 0 and R = 100 (t/c = 0.10); swept strip theory of Barmby, Cunningham & Garrick, exact C(k). Flutter is drawn where it is critical, up to its meeting with the dynamic system's divergence (found directly: circles, open for R -> 0, filled for R = 100); grey: divergence of the dynamic system (p = 0, lift slope 2 pi); black: static divergence of Eq. 18 (lift slope 2 pi AR/(AR + 4 cos L)), with its meetings with flutter (squares). The static divergence speed rises beyond 450 m/s from 20 deg aft."
    xlim: [-60, 60]
    ylim: [0, 450]
    ylabel: "V_F, V_D [m/s]"
    layers:
      - {study: fig11_12_sweep, x: sweep, y: flutter_speed, where: critical, lines: [store0_mass_ratio, shear_ratio], end_at: fig11_meeting, label: "flutter"}
      - {study: fig11_12_sweep, x: sweep, y: divergence_speed, select: {store0_mass_ratio: 0.0}, lines: [shear_ratio], color: "#777777", label: "V_D dynamic"}
      - {study: fig11_12_sweep, x: sweep, y: static_divergence_speed, select: {store0_mass_ratio: 0.0}, lines: [shear_ratio], color: "#000000", label: "V_D Eq. 18"}
      - {study: fig11_meeting, x: meeting_sweep, y: meeting_speed, lines: [store0_mass_ratio, shear_ratio], points: true, label: "meets V_D dynamic"}
      - {study: fig11_meeting_static, x: meeting_sweep, y: meeting_speed, lines: [store0_mass_ratio, shear_ratio], points: true, marker: s, label: "meets V_D Eq. 18"}
  fig12:
    title: "Fig. 12: flutter frequency vs sweep"
    caption: "Flutter frequency vs sweep where flutter is critical, as Fig. 11 (Goland wing, mu_w = 0 and 0.7 at mid-span, c.g. 0.3 c aft, K = 0.1 c; R -> 0 and R = 100; BCG strip theory)."
    xlim: [-60, 60]
    layers:
      - {study: fig11_12_sweep, x: sweep, y: flutter_frequency, where: critical, lines: [store0_mass_ratio, shear_ratio]}
  fig13:
    title: "Fig. 13: flutter speed vs store position"
    caption: "Flutter speed vs wing-store position, unswept Goland wing, several store masses (c.g. 0.3 c aft, K = 0.1 c: chosen), R -> 0 and R = 100 (t/c = 0.10)."
    xlim: [0, 1]
    layers:
      - {study: fig13_14_store_position, x: store0_position, y: flutter_speed, where: critical, lines: [store0_mass_ratio, shear_ratio]}
  fig14:
    title: "Fig. 14: flutter frequency vs store position"
    caption: "Flutter frequency vs wing-store position, as Fig. 13."
    xlim: [0, 1]
    layers:
      - {study: fig13_14_store_position, x: store0_position, y: flutter_frequency, where: critical, lines: [store0_mass_ratio, shear_ratio]}
  fig11_dlm:
    title: "Fig. 11 with the doublet lattice: flutter and divergence speeds vs sweep"
    caption: "Flutter speed vs sweep where flutter is critical, Goland wing, R -> 0, clean and with a 0.7 store at mid-span (c.g. 0.3 c aft, K = 0.1 c: chosen): the paper's swept strip theory (solid; BCG, exact C(k), every 5 deg) beside the doublet-lattice method (dashed; panelaero, N_c x N_s boxes on the half wing and its mirror image as in the legend, Mach 0, every 10 deg; docs/theory.md sec. 7b). Grey: divergence of the dynamic system (strip theory: lift slope 2 pi; the lattice's static and dynamic divergence coincide). The lattice's 3-D loads (tip loss) raise both speeds; Eq. 18's static divergence is in Fig. 11."
    xlim: [-60, 60]
    ylim: [0, 450]
    ylabel: "V_F, V_D [m/s]"
    layers:
      - {study: fig11_12_sweep, x: sweep, y: flutter_speed, where: critical, select: {shear_ratio: 0}, label: "strip"}
      - {study: fig11_12_sweep_dlm, x: sweep, y: flutter_speed, where: critical, select: {shear_ratio: 0}, linestyle: "--", label: "DLM"}
      - {study: fig11_12_sweep, x: sweep, y: divergence_speed, select: {store0_mass_ratio: 0.0, shear_ratio: 0}, color: "#777777", label: "V_D strip"}
      - {study: fig11_12_sweep_dlm, x: sweep, y: divergence_speed, select: {store0_mass_ratio: 0.0, shear_ratio: 0}, color: "#777777", linestyle: "--", label: "V_D DLM"}
  fig12_dlm:
    title: "Fig. 12 with the doublet lattice: flutter frequency vs sweep"
    caption: "Flutter frequency vs sweep where flutter is critical, as Fig. 11 with the doublet lattice (Goland wing, R -> 0, mu_w = 0 and 0.7 at mid-span, c.g. 0.3 c aft, K = 0.1 c): strip theory solid, the lattice dashed (N_c x N_s boxes as in the legend, Mach 0)."
    xlim: [-60, 60]
    layers:
      - {study: fig11_12_sweep, x: sweep, y: flutter_frequency, where: critical, select: {shear_ratio: 0}, label: "strip"}
      - {study: fig11_12_sweep_dlm, x: sweep, y: flutter_frequency, where: critical, select: {shear_ratio: 0}, linestyle: "--", label: "DLM"}
  fig13_dlm:
    title: "Fig. 13 with the doublet lattice: flutter speed vs store position"
    caption: "Flutter speed vs wing-store position, unswept Goland wing, R -> 0, several store masses (c.g. 0.3 c aft, K = 0.1 c: chosen): the paper's strip theory (solid) beside the doublet-lattice method (dashed; N_c x N_s boxes on the half wing as in the legend, Mach 0; docs/theory.md sec. 7b)."
    xlim: [0, 1]
    layers:
      - {study: fig13_14_store_position, x: store0_position, y: flutter_speed, where: critical, select: {shear_ratio: 0}, label: "strip"}
      - {study: fig13_14_store_position_dlm, x: store0_position, y: flutter_speed, where: critical, select: {shear_ratio: 0}, linestyle: "--", label: "DLM"}
  fig14_dlm:
    title: "Fig. 14 with the doublet lattice: flutter frequency vs store position"
    caption: "Flutter frequency vs wing-store position, as Fig. 13 with the doublet lattice: strip theory solid, the lattice dashed (N_c x N_s boxes as in the legend, Mach 0)."
    xlim: [0, 1]
    layers:
      - {study: fig13_14_store_position, x: store0_position, y: flutter_frequency, where: critical, select: {shear_ratio: 0}, label: "strip"}
      - {study: fig13_14_store_position_dlm, x: store0_position, y: flutter_frequency, where: critical, select: {shear_ratio: 0}, linestyle: "--", label: "DLM"}
  claim_2b:
    title: "Claim 2b: the cost of shear flexibility vs R (t/c)^2"
    caption: "Flutter speed of the tip-weight STAND-IN (e_T = 0) vs R at t/c = 0.10, with warping restraint (closed box, solid plate) and without: R enters only as R (t/c)^2, so the axis is R (t/c)^2 x 100 and R = 1000 here is R = 100 at t/c = 0.32. The paper's 'R = 100 lowers V_F by more than 12 %' means V_F below 0.88 of its R -> 0 value; where each curve gets there is in the report's claims table (claim 2b)."
    xlabel: "R at t/c = 0.10, i.e. 100 R (t/c)^2"
    layers:
      - {study: claim_2b_warping, x: shear_ratio, y: flutter_speed, lines: [warping_stiffness], label: "warping restraint"}
      - {study: claim_2b_no_warping, x: shear_ratio, y: flutter_speed, color: "#000000", label: "no warping restraint"}
  claim_8a:
    title: "Claim 8a: a 0.7 store's effect on V_F vs its c.g."
    caption: "Flutter speed of the Goland wing with a 0.7 store at mid-span vs the store's c.g. offset, at five sweeps, K = 0.1 c, with the consistent store kinematics (solid markers) and with the sign of the paper's Eq. 7c (panel 'eq7'); the clean wing's V_F at the same sweep is in the report's claims table."
    panels: store_pitch
    layers:
      - {study: claim_8a_store_cg, x: store0_offset, y: flutter_speed, where: critical, select: {store0_gyration: 0.1}, lines: [sweep]}
  claim_8c:
    title: "Claim 8c: p-k roots at Lambda = -45 deg"
    caption: "V-f and V-g of the clean Goland wing at 45 deg forward sweep, BCG and full swept strip theory: the root that reaches zero frequency is the one that starts as 1st bending (divergence); the flutter root (1st torsion) keeps about 10 Hz."
    kind: vg
    layers:
      - {study: claim_8c_vg, x: speed, lines: [strip_theory]}
  flutter_store_map:
    title: "Flutter speed over store position and mass (beyond the paper)"
    caption: "Flutter speed of the unswept Goland wing (R -> 0) with one store (c.g. 0.3 c aft, K = 0.1 c) over its spanwise position and mass ratio: the map behind the paper's Fig. 13, drawn from study fig13_14_store_position."
    kind: map
    layers:
      - {study: fig13_14_store_position, x: store0_position, y: store0_mass_ratio, z: flutter_speed, select: {shear_ratio: 0}}
