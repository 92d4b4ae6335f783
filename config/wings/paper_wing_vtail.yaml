# The paper's wing (Table 3) and V-tail (Table 4) in one lattice, 20 x 2 panels per
# side each (paper 5.1), controls on the second chordwise row. Body FRD, origin at
# the CG. Wing root quarter chord at (0, 0, -0.9) m: DESIGN.md started at x = +0.35 m,
# which with the fixed-wing pitch on the ruddervators alone (trim.h) left the aircraft
# statically unstable at 80 m/s (M_w > 0, a divergent slow mode, with and without
# interference: the four front propellers' normal force is ahead of the CG). At x = 0
# the mean aerodynamic chord's quarter point is still ahead of the CG (+0.13 m, from
# the -4 deg sweep), as the paper says, and the modes are stable from 50 to 80 m/s.
# V-tail incidence +2 deg (ours): the ruddervators then trim within -0.4..+5.4 deg
# from 50 to 80 m/s (evtol_analyze trim). The V-tail's span is not given by the paper: 2 x 2.5 m panels
# (DESIGN.md), root chord 0.99 m so that taper 0.82 gives the mean chord 0.9 m; its
# root on the fuselage top at x = -3.5 m. These are our choices until the aircraft
# file (lifting-surface issue) checks them with trim and modes.
surfaces:
  - name: wing
    airfoil: naca64a223
    airfoil_dir: ../airfoils
    span_m: 8.0
    root_chord_m: 1.36
    planform: trapezoidal
    taper: 0.57
    sweep_quarter_chord_deg: -4.0
    dihedral_deg: 0.0
    incidence_deg: 8.0
    tip_twist_deg: 0.0
    root_quarter_chord_body_m: [0.0, 0.0, -0.9]
    symmetric: true
    panels: {spanwise_per_side: 20, chordwise: 2}
    controls:
      - {name: aileron_right, span_fraction: [0.6, 0.9], chord_fraction: 0.3, side: right}
      - {name: aileron_left, span_fraction: [0.6, 0.9], chord_fraction: 0.3, side: left}
  - name: vtail
    airfoil: naca64a015
    airfoil_dir: ../airfoils
    span_m: 5.0
    root_chord_m: 0.99
    planform: trapezoidal
    taper: 0.82
    sweep_quarter_chord_deg: -21.8
    dihedral_deg: 38.0
    incidence_deg: 2.0
    tip_twist_deg: 0.0
    root_quarter_chord_body_m: [-3.5, 0.0, -1.0]
    symmetric: true
    panels: {spanwise_per_side: 20, chordwise: 2}
    controls:
      - {name: ruddervator_right, span_fraction: [0.2, 0.8], chord_fraction: 0.3, side: right}
      - {name: ruddervator_left, span_fraction: [0.2, 0.8], chord_fraction: 0.3, side: left}
