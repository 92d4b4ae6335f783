# PROWIM wing, propellers off (Veldhuis 2005, TU Delft PhD thesis; the paper's Figs. 10-11
# case; ../shared/refdata/prowim): straight rectangular wing, semispan 0.64 m on a
# reflection plane (modelled as the full 1.28 m span), chord 0.240 m, A 5.33,
# NACA 64(2)-015A, no twist, sweep or dihedral. Section table: our NACA 64A015 (the
# closest shipped section: same thickness, 6A instead of 6-series thickness form).
surfaces:
  - name: prowim
    airfoil: naca64a015
    airfoil_dir: ../airfoils
    span_m: 1.28
    root_chord_m: 0.24
    planform: trapezoidal
    taper: 1.0
    sweep_quarter_chord_deg: 0.0
    dihedral_deg: 0.0
    incidence_deg: 0.0
    tip_twist_deg: 0.0
    root_quarter_chord_body_m: [0.0, 0.0, 0.0]
    symmetric: true
    panels: {spanwise_per_side: 20, chordwise: 4}
    controls: []
# The PROWIM propellers (the tests' J = 0.85 case), used by `evtol_analyze wing
# --propeller on` and tests/validation/prowim_propeller_wing_test.cpp: 0.2018 m ahead of
# the leading edge (x = c/4 + 0.2018), at 2y/b = +-0.469, inboard-up (the right one
# spins about +x body, i.e. ccw in our convention, the left one cw).
propellers:
  advance_ratio: 0.85
  slipstream: {contraction_length_over_r: 2.0, peak_offset_over_r0: 0.5, initial_spread_over_r0: 0.5,
               tangential_spread_ratio: 1.0, spread_rate: 0.2241, swirl_width_over_rs: 0.6,
               profile_drag_coefficient: 0.01,
               coflow_spread: velocity_ratio}
  units:
    - {rotor: ../rotors/prowim_propeller.yaml, hub_position_body_m: [0.2618, 0.300, 0.0], direction: ccw}
    - {rotor: ../rotors/prowim_propeller.yaml, hub_position_body_m: [0.2618, -0.300, 0.0], direction: cw}
