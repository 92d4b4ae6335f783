# The hover hop (config/missions/hover_hop.yaml: take-off to 20 m, 3 s of hover, landing)
# flown 20 times over wind, a gust, mass, centre of gravity, sensor noise and biases and a
# gyro fault at a dispersed time: a quick check of the stub's low-speed laws (and the
# campaign the test suite flies: tests/integration/campaign_test.cpp). docs/campaigns.md.
#   build/campaign/evtol_campaign run config/campaigns/hover_hop_wind.yaml
campaign:
  name: hover_hop_wind
  scenario: ../scenarios/paper_ground.yaml
  controller: ../controllers/paper_evtol_stub.yaml
  mission: ../missions/hover_hop.yaml
  runs: 20
  seed: 26
  max_s: 90
  set:
    # The scenario's still air (wind_ned_mps) becomes a mean wind with shear and one gust,
    # whose values the dispersions then draw; and a gyro bias fault whose time they draw.
    scenario.wind_ned_mps: null
    scenario.wind:
      mean: {speed_mps: 0, from_deg: 0, reference_height_m: 10, shear: power_law, exponent: 0.143}
      gusts: [{start_s: 15, rise_s: 2, amplitude_ned_mps: [0, 0, 0], shape: pulse}]
    scenario.faults: [{at_s: 20, sensor: gyro, mode: bias, value: 0.001}]
  dispersions:
    - {path: scenario.wind.mean.speed_mps, uniform: {min: 0, max: 6}}          # at 10 m
    - {path: scenario.wind.mean.from_deg, uniform: {min: 0, max: 360}}
    - {path: "scenario.wind.gusts[0].start_s", uniform: {min: 8, max: 30}}
    - {path: "scenario.wind.gusts[0].rise_s", uniform: {min: 1, max: 4}}
    - {path: "scenario.wind.gusts[0].amplitude_ned_mps[1]", normal: {mean: 0, sigma: 1.5, min: -4, max: 4}}
    - {path: "scenario.wind.gusts[0].amplitude_ned_mps[2]", normal: {mean: 0, sigma: 1, min: -2.5, max: 2.5}}
    - {path: aircraft.mass_kg, normal: {mean: 0, sigma: 30, min: -80, max: 80}, apply: add}
    - cg_shift_body_m:
        x: {normal: {mean: 0, sigma: 0.03, min: -0.08, max: 0.08}}
        y: {uniform: {min: -0.02, max: 0.02}}
    - {path: scenario.seed, seed: {}}                                          # sensor noise
    - {path: sensors.imu.accel_bias_mps2, uniform: {min: 0.01, max: 0.05}}    # turn-on bias sigma
    - {path: sensors.barometer.pressure_bias_pa, uniform: {min: 0, max: 100}}
    - {path: "scenario.faults[0].at_s", uniform: {min: 10, max: 30}}
    - {path: "scenario.faults[0].value", normal: {mean: 0, sigma: 0.002}}     # rad/s
  criteria:
    touchdown_sink_rate_mps: {max: 1.0}
    max_height_m: {max: 21.5}                         # the 20 m capture's overshoot
    max_abs_roll_deg: {max: 10}
    max_abs_pitch_deg: {max: 10}
    touchdown_distance_m: {max: 25}                   # the stub holds velocity, not position
    final_state_of_charge: {min: 0.9}
