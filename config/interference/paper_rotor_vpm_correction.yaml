# Slipstream correction factors (paper 4.4), written by evtol_fit_correction.
slipstream_correction:
  rotor: paper_rotor
  source: "evtol_fit_correction --targets lift from out/vpm_transition/reference.yaml (evtol_vpm --config config/vpm/paper_rotor_transition.yaml)"
  tilt_deg: [45]
  mu: [0.15, 0.25]
  alpha_s_deg: [-30, -20, -10]
  axial: [0.842608068356, 1.0680467838, 1.23360491871, 0.860930648592, 1.21315921685, 0.562487267262]
  tangential: [0.842608068356, 1.0680467838, 1.23360491871, 0.860930648592, 1.21315921685, 0.562487267262]
