# The paper's aircraft trimmed in hover 100 m above the origin, in a 5 m/s wind from the
# north with moderate von Karman turbulence as a frozen field (docs/model/turbulence.md,
# "A frozen field"): each blade element and lattice control point reads the field where it
# is, so the rotors see the eddies smaller than their discs once a turn (the blade-passage
# content of their thrust). The field: 256 x 32 x 32 m of 0.5 m cells, drawn with 8785C's
# scales at 100 m (L_u = L_v 262 m, L_w 100 m, sigma_u = sigma_v 2.1 m/s, sigma_w
# 1.5 m/s), a 33 km line for the eddies larger than the box; drawn at the start in about
# 1.5 s, kept in 25 MB (12 bytes a cell).
scenario:
  name: paper_hover_turbulence_field
  vehicle_id: 1
  aircraft: ../aircraft/paper_evtol.yaml
  sensors: ../sensors/hil_default.yaml
  seed: 42
  origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}
  initial:
    kind: trim
    airspeed_mps: 0
    altitude_m: 100
    heading_deg: 0
    rotor_speed_radps: 100     # 150 m/s tip speed
  wind:
    mean: {speed_mps: 5, from_deg: 0, reference_height_m: 100, shear: none}
  turbulence:
    model: von_karman
    level: moderate
    seed: 1
    field: {reference_height_m: 100, spacing_m: 0.5, cells: [512, 64, 64], line_cells: 65536}
  temperature_offset_k: 0
  timing: {mode: lockstep, frame_s: 0.02, steps_per_frame: 4}   # paper 5.1
  lockstep: {command_timeout_s: 1.0, timeout_policy: hold_last}
  no_controller: hold
  status_period_frames: 10
