# Slipstream correction factors (paper 4.4), written by evtol_fit_correction.
slipstream_correction:
  rotor: paper_rotor
  source: "evtol_fit_correction --targets lift from out/vpm_transition/reference.yaml (evtol_vpm --config config/vpm/paper_rotor_transition.yaml)"
  tilt_deg: [45]
  mu: [0.1, 0.2]
  alpha_s_deg: [-45, -25, -10]
  axial: [0.569441484875, 0.751679959132, 1.123264458, 0.450575057787, 1.04353001176, 1.01691983558]
  tangential: [0.569441484875, 0.751679959132, 1.123264458, 0.450575057787, 1.04353001176, 1.01691983558]
