# The CI config: config/config.yaml with coarser axes (2-5 values), fewer V-g speeds,
# narrower meeting searches and 4 x 12 doublet lattices (3 % below the converged V_F), so
# that the whole DAG runs in well under a minute.  An extending config may change only
# axes, options and chunk sizes (config/README.md), so bases, captions and plots cannot
# drift from the paper's config.
extends: config.yaml  # relative to this file
chunk_size: 4
studies:
  fig02_goland:
    axes: {wing.sweep: {start: -50, stop: 10, num: 3}, wing.shear_ratio: [0, 100]}
  fig02_tip_weight_stand_in:
    axes: {wing.sweep: {start: -50, stop: 10, num: 3}, wing.shear_ratio: [0, 100]}
  fig03_tip_store_mass:
    axes: {wing.sweep: [-30, 0], tip_store.mass_ratio: [0.0, 0.5]}
  fig04_tip_store_offset:
    axes: {wing.sweep: [-30, 0], tip_store.offset: [-0.2, 0.0]}
  fig05_wing_store_position:
    axes: {wing.sweep: [-30, 0], "stores[0].position": [0.25, 0.75]}
  fig06_shear_flexibility:
    axes: {wing.shear_ratio: [0, 100, 1000], "stores[0].mass_ratio": [0.0, 0.5]}
  fig07_store_mass:
    axes: {"stores[0].mass_ratio": {start: 0.0, stop: 1.0, num: 3}, "stores[0].position": [0.25, 0.75]}
  fig08_tip_mass_and_store_position:
    axes: {"stores[0].position": {start: 0.0, stop: 1.0, num: 5}, tip_store.mass_ratio: [0.0, 1.0]}
  fig09_vg_tip_weight:
    options: {speeds: {start: 5, stop: 400, num: 20}}
  fig10_tip_weight_offset:
    axes: {tip_store.offset: [-0.1, 0.0, 0.5]}
  fig11_12_sweep:
    axes: {wing.sweep: [-60, -30, 0, 30, 60], wing.shear_ratio: [0]}
  fig11_meeting:
    axes: {wing.shear_ratio: [0]}
    options: {sweep_range: [-60, -35]}
  fig11_meeting_static:
    axes: {wing.shear_ratio: [0]}
    options: {sweep_range: [-60, -35]}
  fig11_12_sweep_dlm:
    axes: {wing.sweep: [-30, 0, 30], wing.shear_ratio: [0], aero.panels_chordwise: [4], aero.panels_spanwise: [12]}
    chunk_size: 6  # one job (a job's start-up costs more than its three 4 x 12 lattices)
  fig13_14_store_position:
    axes: {"stores[0].position": [0.0, 0.5, 1.0], "stores[0].mass_ratio": [0.1, 0.7], wing.shear_ratio: [0]}
  fig13_14_store_position_dlm:
    axes: {"stores[0].position": [0.0, 0.5, 1.0], "stores[0].mass_ratio": [0.1, 0.7], wing.shear_ratio: [0], aero.panels_chordwise: [4], aero.panels_spanwise: [12]}
  table1_goland:
    axes: {aero.panels_chordwise: [4], aero.panels_spanwise: [12]}
  table1_stand_in:
    axes: {solver.terms: [7], wing.shear_ratio: [0, 100], wing.plate_thickness_ratio: [0.29]}
  warping_effect:
    axes: {wing.shear_ratio: [0]}
  claim_2b_warping:
    axes: {wing.shear_ratio: [0, 500, 1000, 1500]}
  claim_2b_no_warping:
    axes: {wing.shear_ratio: [0, 500, 1000, 1500]}
  claim_5c_store_cg:
    axes: {"stores[0].position": {start: 0.0, stop: 1.0, num: 5}, tip_store.mass_ratio: [0.0, 1.0]}
  claim_7_tip_weight:
    axes: {tip_store.mass_ratio: [0.2, 1.0], tip_store.gyration: [0.1, 0.5]}
  claim_8a_store_cg:
    axes: {wing.sweep: [-30, 0, 60], "stores[0].offset": [0.0, 0.3], "stores[0].gyration": [0.1]}
  claim_8a_strip_theory:
    axes: {wing.sweep: [0, 60], aero.strip_theory: [bcg, full]}
  claim_8b_dynamic:
    axes: {aero.strip_theory: [bcg], wing.store_pitch: [consistent]}
    options: {sweep_range: [-60, -35]}
  claim_8b_static:
    axes: {aero.strip_theory: [bcg], wing.store_pitch: [consistent]}
    options: {sweep_range: [-60, -35]}
  claim_8c_vg:
    axes: {aero.strip_theory: [bcg]}
    options: {speeds: {start: 5, stop: 300, num: 20}}
