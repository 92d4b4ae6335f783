# The PX4-flyable quad tilt-rotor (aircraft/quad_tiltrotor_px4.yaml) at rest on its gear,
# rotors stopped, as PX4 SITL meets it (docs/px4.md): 4 ms frames of one RK4 step each, so
# that every HIL_SENSOR (IMU at 250 Hz, sensors/hil_250hz.yaml) is one lockstep frame; the
# sim runs freely in real time on the initial controls until the autopilot's first answer
# (no_controller: free_run; the adapter's command writer appears with that answer), as
# Gazebo streams its sensors until PX4's first actuator message, then lockstep.
scenario:
  name: quad_px4_ground
  vehicle_id: 1
  aircraft: ../aircraft/quad_tiltrotor_px4.yaml
  sensors: ../sensors/hil_250hz.yaml
  seed: 42
  origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}
  start_utc: 2026-06-21T10:00:00Z   # the calendar of sim time 0 (GNSS and PX4's clocks)
  initial:
    kind: ground
    heading_deg: 0
    rotor_speed_radps: 0
    collective_deg: 12
  wind_ned_mps: [0, 0, 0]
  temperature_offset_k: 0
  timing: {mode: lockstep, frame_s: 0.004, steps_per_frame: 1}
  lockstep: {command_timeout_s: 1.0, timeout_policy: hold_last}
  no_controller: free_run
  status_period_frames: 50
