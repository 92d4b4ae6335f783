# The paper's aircraft at rest on its gear at the origin, rotors idling at flat pitch:
# where a whole flight starts (take-off).
scenario:
  name: paper_ground
  vehicle_id: 1
  aircraft: ../aircraft/paper_evtol.yaml
  sensors: ../sensors/hil_default.yaml
  seed: 42
  origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}
  initial:
    kind: ground
    heading_deg: 0
    rotor_speed_radps: 100
    collective_deg: 0
  wind_ned_mps: [0, 0, 0]
  temperature_offset_k: 0
  timing: {mode: lockstep, frame_s: 0.02, steps_per_frame: 4}
  lockstep: {command_timeout_s: 1.0, timeout_policy: hold_last}
  no_controller: hold
  status_period_frames: 10
