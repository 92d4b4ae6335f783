# Sensor suite of the paper's HIL set-up (the paper gives no sensor figures; these are
# the orders of magnitude of common flight-controller parts, from their data sheets).
# 1-sigma values per sample at the 50 Hz frame rate unless the key says otherwise.
sensors:
  imu:
    # ADIS16470-class MEMS IMU: accel noise density 0.23 mg/sqrt(Hz), gyro 0.008 deg/s/sqrt(Hz),
    # over a 25 Hz bandwidth (50 Hz samples): 0.011 m/s^2 and 7e-4 rad/s.
    accel_noise_mps2: 0.011
    accel_bias_mps2: 0.02
    accel_bias_walk_mps2_per_sqrt_s: 0.0005
    gyro_noise_radps: 0.0007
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
