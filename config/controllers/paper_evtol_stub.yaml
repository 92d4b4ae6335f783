# The flight-control stub for the paper's aircraft (flight_control_stub/controller_config.h).
# Gains are ours, set by hand from the aircraft's inertia and control power (README,
# "Flight-control stub"); nothing here is fitted to a flight.
controller:
  name: evtol_stub
  aircraft: ../aircraft/paper_evtol.yaml
  rotor_speed_radps: 100          # tip speed 150 m/s, held; thrust by collective (paper: variable pitch)
  # Level-flight trim of paper_evtol.yaml along its tilt schedule at 150 m/s tip speed, with
  # interference (evtol_analyze trim --aircraft config/aircraft/paper_evtol.yaml --speed V
  # --tip-speed-mps 150; tools/controllers/feedforward_table.sh prints this table). pitch_control
  # is the trim's pitch effector (analysis/trim.h). The last speed is the highest the stub will
  # accept in a mission.
  feedforward:
    speed_mps:         [0.0,    10.0,   20.0,   25.0,   30.0,   35.0,   40.0,   45.0,   50.0,   52.5,   55.0,   60.0,   65.0,   70.0,   75.0,   80.0,   85.0]
    collective_deg:    [10.495, 10.003, 9.385,  9.229,  9.039,  9.087,  9.188,  12.167, 21.256, 24.376, 26.207, 28.249, 30.200, 32.066, 33.851, 35.558, 37.189]
    pitch_deg:         [0.146,  -0.909, -0.260, 1.226,  2.441,  3.832,  4.173,  2.999,  1.031,  1.425,  3.444,  1.707,  0.404,  -0.591, -1.365, -1.978, -2.468]
    pitch_control_deg: [-0.048, -0.846, -0.920, -0.817, -0.969, -1.302, -1.264, -0.743, -0.643, -0.763, 0.351,  -1.920, -3.379, -4.342, -4.987, -5.423, -5.721]
  mixer:
    # Rotors: from their positions and spin directions in the aircraft file (pseudo-inverse
    # allocation, controller_config.h); a counter-clockwise rotor's drag torque yaws the
    # airframe by ccw_rotor_yaw (checked against the model in tests/unit/flight_controller_test.cpp).
    # Torque per thrust at hover: 549 N m / 3180 N at 10 deg (evtol_analyze rotor --config
    # config/rotors/paper_rotor.yaml --tip-speed-mps 150 --collective-sweep 9:11:3).
    ccw_rotor_yaw: 1
    rotor_torque_per_thrust_m: 0.172
    # Surfaces: deflection (trailing edge down +) per unit axis command; the pitch axis is
    # the trim's pitch control (nose up +), so the tail takes -1 of it.
    surfaces:
      aileron_right: {pitch: 0, roll: -1, yaw: 0}
      aileron_left: {pitch: 0, roll: 1, yaw: 0}
      ruddervator_right: {pitch: -1, roll: 0, yaw: 1}
      ruddervator_left: {pitch: -1, roll: 0, yaw: -1}
  estimator:
    attitude_gain_radps: 0.3
    gyro_bias_gain_radps2: 0.01
    heading_gain_radps: 0.2
    velocity_gain_per_s: 1.0
    height_gain_per_s: 1.0
    climb_gain_per_s2: 0.3
    gnss_latency_s: 0.1            # as config/sensors/hil_default.yaml
    # The GNSS antenna (at the CG in the sensor model) above the ground with the aircraft on
    # its gear: the contacts 1.1 m below the CG less the 4.9 cm static sink (aircraft file).
    # For a controller that joins in the air (estimator.h): heights above home.
    gnss_height_on_ground_m: 1.05
    acceleration_filter_s: 0.3
    magnetic_field_ned_gauss: [0.213, 0.015, 0.436]   # the world model at the field
  multirotor:
    speed_to_pitch_deg_per_mps: 2.0
    speed_integral_deg_per_m: 0.2
    max_pitch_down_deg: 8
    max_pitch_up_deg: 5
    lateral_to_roll_deg_per_mps: 2.0
    max_roll_deg: 10
    height_to_climb_per_s: 0.5
    climb_to_collective: {kp: 0.012, ki: 0.006, limit_deg: 10}   # rad per m/s (84 m/s^2 per rad)
    attitude_to_rate_per_s: 1.5
    heading_to_rate_per_s: 0.5
    max_yaw_rate_deg_s: 5
    pitch_rate: {kp: 0.08, ki: 0.08, limit_deg: 5}   # rad per rad/s (51 rad/s^2 per rad)
    roll_rate: {kp: 0.06, ki: 0.06, limit_deg: 5}    # (82 rad/s^2 per rad)
    yaw_rate: {kp: 0.35, ki: 0.2, limit_deg: 4}      # (torque split: 3 rad/s^2 per rad)
    yaw_differential_tilt: 2.0                       # rad of tilt per rad of yaw command
  fixed_wing:
    speed_to_collective: {kp: 0.0175, ki: 0.00175, limit_deg: 12}   # rad per m/s
    height_to_climb_per_s: 0.3
    climb_to_pitch: {kp: 0.0175, ki: 0.0035, limit_deg: 8}          # rad per m/s
    max_pitch_down_deg: 8
    max_pitch_up_deg: 12
    heading_to_roll: 1.0
    max_roll_deg: 20
    attitude_to_rate_per_s: 1.5
    pitch_rate: {kp: 1.0, ki: 1.0, limit_deg: 25}   # rad per rad/s at the reference speed; the limit scaled
                                                    # by (60 / V)^2 too: 15 deg at 77 m/s, the surfaces' own limit
    roll_rate: {kp: 0.3, ki: 0.1, limit_deg: 12}
    yaw_damper: 0.5                 # rad per rad/s of yaw rate off a coordinated turn's
    sideslip_to_yaw: {kp: 1.0, ki: 0.5, limit_deg: 10}   # rad per rad of sideslip: coordinates the turn
    reference_speed_mps: 60
  profile:
    acceleration_mps2: 1.0
    deceleration_mps2: 0.8
    max_climb_mps: 3
    max_descent_mps: 2
    fixed_wing_max_climb_mps: 4
    fixed_wing_max_descent_mps: 3
    turn_rate_deg_s: 3
    tilt_rate_deg_s: 5
    speed_tolerance_mps: 1.5
    height_tolerance_m: 3
    heading_tolerance_deg: 3
  landing:
    takeoff_climb_mps: 1.5
    descent_mps: 1.5
    final_height_m: 5
    final_descent_mps: 0.4
    touchdown_height_m: 0.3
    touchdown_s: 1.0
    idle_collective_deg: 0
    spool_down_s: 3
    max_hover_speed_for_landing_mps: 1.5
  envelope:
    min_height_m: 20
    max_height_m: 3000
    max_leg_s: 300
    abort_roll_deg: 45
    abort_pitch_deg: 30
    collective_min_deg: -10
    collective_max_deg: 50
    surface_limit_deg: 15
