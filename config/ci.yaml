# Coarse versions of every study of config/config.yaml (same names, 2-3 values per axis):
# the same DAG in well under a minute, for CI.  Written from config.yaml; keep in step.
chunk_size: 4
studies:
  fig02_goland:
    analysis: divergence
    base:
      wing: &id001
        semispan: 6.096
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
    axes:
      wing.sweep:
        start: -50
        stop: 10
        num: 3
      wing.shear_ratio:
      - 0
      - 100
  fig02_tip_weight_stand_in:
    analysis: divergence
    base:
      wing:
        semispan: 5.633
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
    axes:
      wing.sweep:
        start: -50
        stop: 10
        num: 3
      wing.shear_ratio:
      - 0
      - 100
  fig03_tip_store_mass:
    analysis: static
    base:
      wing:
        semispan: 5.633
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        shear_ratio: 100
      tip_store:
        mass_ratio: 0.0
        offset: 0.0
        gyration: 0.1
    axes:
      wing.sweep:
      - -30
      - 0
      tip_store.mass_ratio:
      - 0.0
      - 0.5
    options:
      pressure_ratio: 0.7
  fig04_tip_store_offset:
    analysis: static
    base:
      wing:
        semispan: 5.633
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        shear_ratio: 100
      tip_store:
        mass_ratio: 0.5
        offset: 0.0
        gyration: 0.1
    axes:
      wing.sweep:
      - -30
      - 0
      tip_store.offset:
      - -0.2
      - 0.0
    options:
      pressure_ratio: 0.7
  fig05_wing_store_position:
    analysis: static
    base:
      wing:
        semispan: 5.633
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        shear_ratio: 100
      stores:
      - mass_ratio: 0.5
        position: 0.5
        offset: 0.0
        gyration: 0.1
    axes:
      wing.sweep:
      - -30
      - 0
      stores[0].position:
      - 0.25
      - 0.5
    options:
      pressure_ratio: 0.7
  fig06_shear_flexibility:
    analysis: modes
    base:
      wing: *id001
      stores:
      - mass_ratio: 0.0
        position: 0.5
        offset: 0.3
        gyration: 0.1
    axes:
      wing.shear_ratio:
      - 0
      - 10
      stores[0].mass_ratio:
      - 0.0
      - 0.5
  fig07_store_mass:
    analysis: modes
    base:
      wing:
        semispan: 6.096
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        shear_ratio: 100
      stores:
      - mass_ratio: 0.0
        position: 0.5
        offset: 0.3
        gyration: 0.1
    axes:
      stores[0].mass_ratio:
        start: 0.0
        stop: 1.0
        num: 3
      stores[0].position:
      - 0.25
      - 0.5
  fig08_tip_mass_and_store_position:
    analysis: modes
    base:
      wing:
        semispan: 6.096
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        shear_ratio: 100
      stores:
      - mass_ratio: 0.5
        position: 0.5
        offset: 0.3
        gyration: 0.1
      tip_store:
        mass_ratio: 0.0
        offset: 0.0
        gyration: 0.1
    axes:
      stores[0].position:
        start: 0.0
        stop: 1.0
        num: 3
      tip_store.mass_ratio:
      - 0.0
      - 0.1
  fig09_vg_tip_weight:
    analysis: vg
    base:
      wing:
        semispan: 5.633
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        warping: true
      tip_store:
        mass_ratio: 0.2
        offset: 0.0
        gyration: 0.1
    axes:
      wing.shear_ratio:
      - 0
      - 100
    options:
      speeds:
        start: 5
        stop: 400
        num: 20
      roots: 4
  fig10_tip_weight_offset:
    analysis: flutter
    base:
      wing:
        semispan: 5.633
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        warping: true
      tip_store:
        mass_ratio: 0.2
        offset: 0.0
        gyration: 0.1
    axes:
      tip_store.offset:
        start: -0.1
        stop: 0.5
        num: 3
      wing.shear_ratio:
      - 0
      - 100
  fig11_12_sweep:
    analysis: flutter
    base:
      wing: *id001
      stores:
      - mass_ratio: 0.0
        position: 0.5
        offset: 0.3
        gyration: 0.1
    axes:
      wing.sweep:
        start: -60
        stop: 60
        num: 3
      stores[0].mass_ratio:
      - 0.0
      - 0.7
      wing.shear_ratio:
      - 0
      - 100
  fig13_14_store_position:
    analysis: flutter
    base:
      wing: *id001
      stores:
      - mass_ratio: 0.1
        position: 0.5
        offset: 0.3
        gyration: 0.1
    axes:
      stores[0].position:
        start: 0.0
        stop: 1.0
        num: 3
      stores[0].mass_ratio:
      - 0.1
      - 0.3
      wing.shear_ratio:
      - 0
      - 100
  table1_goland:
    analysis: flutter
    base:
      wing:
        semispan: 6.096
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
    axes:
      solver.terms:
      - 4
      - 7
  table1_stand_in:
    analysis: flutter
    base:
      wing:
        semispan: 5.633
        chord: 1.8288
        elastic_axis: 0.33
        mass_axis: 0.43
        mass: 35.71
        pitch_inertia: 8.64
        bending_stiffness: 9770000.0
        torsion_stiffness: 987000.0
        warping: true
      tip_store:
        mass_ratio: 0.2
        offset: 0.0
        gyration: 0.1
    axes:
      tip_store.offset:
      - 0.0
      - 0.1
      solver.terms:
      - 4
      - 7
figures:
  fig02:
    caption: Normal divergence pressure vs sweep for several R. Goland wing (AR 6.67)
      and a STAND-IN for Goland & Luke's AR 6.16 tip-weight wing (Goland wing, semispan
      5.633 m; the real wing's data are not public). Equivalent plate t/c = 0.10.
  fig03:
    caption: theta_eff/theta_0 along the span, R = 100, q_n = 0.7 (q_n)_div, for several
      sweeps and tip-store masses mu_T. STAND-IN AR 6.16 wing; tip store K = 0.1 c
      on the elastic axis; theta_0 = 1 deg, store weights on (g = 9.80665).
  fig04:
    caption: theta_eff/theta_0 along the span, R = 100, q_n = 0.7 (q_n)_div, for several
      sweeps and tip-store c.g. offsets xi_T (mu_T = 0.5, K = 0.1 c). STAND-IN AR
      6.16 wing; theta_0 = 1 deg, store weights on.
  fig05:
    caption: theta_eff/theta_0 along the span, R = 100, q_n = 0.7 (q_n)_div, for several
      sweeps and wing-store positions eta_w (mu_w = 0.5, store c.g. on the elastic
      axis, K = 0.1 c). STAND-IN AR 6.16 wing; theta_0 = 1 deg, store weights on.
  fig06:
    caption: '1st/2nd bending and torsion frequencies vs R, Goland wing, clean and
      with a mid-span store (mu_w = 0.5, c.g. 0.3 c aft, K = 0.1 c: chosen). The four
      lowest modes by number; on the clean wing at R -> 0 they are 1st bending, 1st
      torsion, 2nd torsion (27 % bending strain energy, often called 2nd bending)
      and 2nd bending; with the store all but the first are coupled. Equivalent plate
      t/c = 0.10.'
  fig07:
    caption: The four frequencies vs store mass mu_w for three store positions, Goland
      wing, R = 100; store c.g. 0.3 c aft, K = 0.1 c (chosen). Curves follow the ascending-order
      branches, named by their character at mu_w = 0.
  fig08:
    caption: '1st/2nd bending frequencies vs wing-store position eta_w for several
      tip-store masses mu_T; Goland wing, R = 100, mu_w = 0.5 (c.g. 0.3 c aft, K =
      0.1 c; tip store on the axis, K = 0.1 c: chosen). Curves follow the ascending-order
      branches that are 1st/2nd bending with the store at the root (eta_w = 0).'
  fig09:
    caption: 'Frequency and damping of the four lowest p-k roots vs lambda, R -> 0
      (solid) and R = 100 (dashed), warping restraint on, e_T = 0 (case I). STAND-IN
      for the AR 6.16 tip-weight wing (Goland wing, semispan 5.633 m, tip store 0.2
      wing masses on the elastic axis, K = 0.1 c). lambda = V/(b w_alpha) with b =
      c/2 and w_alpha = (pi/2l) sqrt(GJ/I_alpha) = 94.3 rad/s, the uncoupled torsion
      frequency (chosen: the paper does not define w_alpha; docs/theory.md sec. 10).'
  fig10:
    caption: Flutter speed lambda_F = V_F/(b w_alpha) vs tip-weight c.g. offset, R
      -> 0 and R = 100, warping restraint on. STAND-IN for the AR 6.16 tip-weight
      wing (Goland wing, semispan 5.633 m, tip store 0.2 wing masses, K = 0.1 c).
      b = c/2, w_alpha = (pi/2l) sqrt(GJ/I_alpha) = 94.3 rad/s (chosen; docs/theory.md
      sec. 10).
  fig11:
    caption: 'Flutter speed vs sweep, Goland wing, clean and with a 0.7 store at mid-span
      (c.g. 0.3 c aft, K = 0.1 c: chosen), R -> 0 and R = 100; dashed: divergence
      speed of the dynamic system. Theodorsen strip theory (BAH swept variant), exact
      C(k).'
  fig12:
    caption: Flutter frequency vs sweep, as Fig. 11.
  fig13:
    caption: 'Flutter speed vs wing-store position, unswept Goland wing, several store
      masses (c.g. 0.3 c aft, K = 0.1 c: chosen), R -> 0 and R = 100.'
  fig14:
    caption: Flutter frequency vs wing-store position, as Fig. 13.
