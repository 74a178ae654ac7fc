# kind: case
# about: vg with --out and --plot: a bad case writes neither file
# args: vg {case} --speeds 5:50:2 --out vg.nc --plot vg.png
# expect: stores[0].gyration = -0.1
# expect: must be a number in [0, 5]
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
stores:
  - {mass_ratio: 0.5, position: 0.5, gyration: -0.1}
