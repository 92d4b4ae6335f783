# The paper's aircraft trimmed in level flight at 80 m/s, 100 m above the origin, for the
# paper's 5.3 elevator disturbance (tools/plots/fig22_24.sh).
scenario:
  name: paper_pulse_80
  vehicle_id: 1
  aircraft: ../aircraft/paper_evtol.yaml
  sensors: ../sensors/hil_default.yaml
  seed: 42
  origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}
  initial:
    kind: trim
    airspeed_mps: 80
    altitude_m: 100
    heading_deg: 0
    rotor_speed_radps: 100
  wind_ned_mps: [0, 0, 0]
  temperature_offset_k: 0
  timing: {mode: lockstep, frame_s: 0.02, steps_per_frame: 4}
  lockstep: {command_timeout_s: 1.0, timeout_policy: hold_last}
  no_controller: hold
  status_period_frames: 10
