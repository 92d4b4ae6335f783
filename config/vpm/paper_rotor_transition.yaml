# Vortex-particle runs of the paper's rotor over tilt-transition states (paper 4.4):
# the wing row of Fig. 18 in hub axes, velocities averaged over two revolutions, for
# evtol_fit_correction. deploy/make_vpm_correction.sh runs this file and the fit and
# writes config/interference/paper_rotor_vpm_correction.yaml.
#
# States: mu x alpha_s over the transition (the schedule in ../aircraft/paper_evtol.yaml
# goes from 35 m/s at 5 deg of tilt to 50 m/s at 60 deg; at a 150 m/s tip speed that is
# mu 0.17-0.26 edgewise and alpha_s about -tilt). tilt_deg is only the table's
# label: the control points are fixed in hub axes, so an isolated rotor's flow depends on
# the tilt only through alpha_s, and one tilt entry carries the table (the lookup holds
# it for every tilt). Thrust: 2500 N per rotor, between the hover share of the 2000 kg
# aircraft (3270 N) and what the rotors carry once the wing lifts (at 45 m/s the wing at
# CL 0.8 carries about 40 % of the weight); the collective from the real-time model's
# trim to it, so the VPM run and the simulation describe the same rotor state. States
# with more axial flow (alpha_s -60 deg at mu 0.2: 52 m/s through the disc) cannot
# reach that thrust within the collective range and are left out.
vpm_run:
  rotor_file: ../rotors/paper_rotor.yaml
  numerics:
    azimuth_step_deg: 15
    revolutions: 6
    average_revolutions: 2
    core_overlap: 1.0
    viscosity_m2ps: 1.5e-5
    wake_length_over_r: 4
    relaxation: 0.3
    start_revolutions: 1
  air: {density_kgpm3: 1.225, speed_of_sound_mps: 340.3}
  control_points:
    chord_m: 1.0
    chord_hub: [1, 0, 0]
    lift_hub: [0, 0, -1]
    row: {x_over_r: 1.0, z_over_r: 0.5, y_over_r: [-2.0, 2.0], count: 41}
  cases:
    - {tilt_deg: 45, mu: 0.1, alpha_s_deg: -45, omega_radps: 100, thrust_n: 2500}
    - {tilt_deg: 45, mu: 0.1, alpha_s_deg: -25, omega_radps: 100, thrust_n: 2500}
    - {tilt_deg: 45, mu: 0.1, alpha_s_deg: -10, omega_radps: 100, thrust_n: 2500}
    - {tilt_deg: 45, mu: 0.2, alpha_s_deg: -45, omega_radps: 100, thrust_n: 2500}
    - {tilt_deg: 45, mu: 0.2, alpha_s_deg: -25, omega_radps: 100, thrust_n: 2500}
    - {tilt_deg: 45, mu: 0.2, alpha_s_deg: -10, omega_radps: 100, thrust_n: 2500}
