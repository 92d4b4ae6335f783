# Slipstream correction factors (paper 4.4), written by evtol_fit_correction.
slipstream_correction:
  rotor: paper_rotor
  source: "evtol_fit_correction --targets lift from out/vpm_transition/reference.yaml (evtol_vpm --config config/vpm/paper_rotor_transition.yaml)"
  tilt_deg: [45]
  mu: [0.15, 0.25]
  alpha_s_deg: [-30, -20, -10]
  axial: [0.872490285766, 1.25707205307, 1.32586531533, 0.862318504959, 1.22243412606, 0.451463972579]
  tangential: [0.872490285766, 1.25707205307, 1.32586531533, 0.862318504959, 1.22243412606, 0.451463972579]
