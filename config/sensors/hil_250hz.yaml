# The sensor suite of hil_default.yaml with the IMU at 250 Hz, as PX4's lockstep set-ups
# run it (Gazebo's IMU at 250 Hz; docs/px4.md): a scenario with 4 ms frames samples the IMU
# every frame, the magnetometer, barometer and air data at 50 Hz and the GNSS at 10 Hz,
# and HIL_SENSOR's fields_updated says which of them are new.
# The same parts' noise densities over the 125 Hz bandwidth of 250 Hz samples: the
# per-sample noise of hil_default.yaml times sqrt(5).
sensors:
  imu:
    # ADIS16470-class MEMS IMU: accel noise density 0.23 mg/sqrt(Hz), gyro 0.008 deg/s/sqrt(Hz),
    # over a 125 Hz bandwidth (250 Hz samples): 0.025 m/s^2 and 1.6e-3 rad/s.
    accel_noise_mps2: 0.025
    accel_bias_mps2: 0.02
    accel_bias_walk_mps2_per_sqrt_s: 0.0005
    gyro_noise_radps: 0.0016
    gyro_bias_radps: 0.001
    gyro_bias_walk_radps_per_sqrt_s: 0.00002
  magnetometer:
    rate_hz: 50
    # Earth field near Munich (48 N, 11.6 E): about 48.5 uT total, inclination 64 deg,
    # declination 4 deg east (World Magnetic Model, rounded).
    field_ned_gauss: [0.213, 0.015, 0.436]
    noise_gauss: 0.002
    bias_gauss: 0.0
  barometer:
    rate_hz: 50
    # MS5611-class: 1.2 Pa RMS at its highest oversampling; absolute accuracy +-150 Pa.
    pressure_noise_pa: 1.5
    pressure_bias_pa: 50.0
    temperature_noise_k: 0.1
  air_data:
    rate_hz: 50
    # MS4525DO-class differential sensor (1 psi range).
    differential_pressure_noise_pa: 1.5
    vanes: true
    vane_noise_rad: 0.0035
  gnss:
    # u-blox M9-class receiver at 10 Hz.
    rate_hz: 10
    latency_s: 0.1
    horizontal_noise_m: 1.0
    vertical_noise_m: 2.0
    velocity_noise_mps: 0.05
    satellites: 14
