# The paper's whole profile (config/missions/paper_profile.yaml, paper 5.2 / Fig. 21: take-off,
# climb, transition, 80 m/s cruise with a 90 deg heading change, back-transition, landing)
# flown 40 times over the mean wind, its shear, a vertical gust in the cruise, MIL-F-8785C
# turbulence (light or moderate, docs/model/turbulence.md), mass, centre of gravity and sensor
# noise. Each run is about 480 s of flight, some 20 s of one core.
#   build/campaign/evtol_campaign run config/campaigns/paper_profile_wind.yaml
# (report: out/campaigns/paper_profile_wind/report.html; docs/campaigns.md)
#
campaign:
  name: paper_profile_wind
  scenario: ../scenarios/paper_ground.yaml
  controller: ../controllers/paper_evtol_stub.yaml
  mission: ../missions/paper_profile.yaml
  runs: 40
  seed: 21
  max_s: 900
  set:
    scenario.wind_ned_mps: null
    scenario.wind:
      mean: {speed_mps: 0, from_deg: 0, reference_height_m: 10, shear: power_law, exponent: 0.143}
      gusts: [{start_s: 200, rise_s: 3, amplitude_ned_mps: [0, 0, 0], shape: pulse}]
    scenario.turbulence: {model: dryden, level: light, seed: 1}
  dispersions:
    - {path: scenario.wind.mean.speed_mps, uniform: {min: 0, max: 8}}      # at 10 m; x1.4 at 100 m
    - {path: scenario.wind.mean.from_deg, uniform: {min: 0, max: 360}}
    - {path: scenario.wind.mean.exponent, uniform: {min: 0.1, max: 0.25}}  # open sea .. suburbs
    - {path: "scenario.wind.gusts[0].start_s", uniform: {min: 120, max: 260}}  # in the cruise
    - {path: "scenario.wind.gusts[0].rise_s", uniform: {min: 1, max: 5}}
    - {path: "scenario.wind.gusts[0].amplitude_ned_mps[2]", normal: {mean: 0, sigma: 2, min: -4, max: 4}}
    - {path: aircraft.mass_kg, normal: {mean: 0, sigma: 30, min: -80, max: 80}, apply: add}
    - cg_shift_body_m:
        x: {normal: {mean: 0, sigma: 0.03, min: -0.08, max: 0.08}}
    - {path: scenario.seed, seed: {}}                                      # sensor noise
    - {path: scenario.turbulence.level, choice: [light, moderate]}
    - {path: scenario.turbulence.seed, seed: {}}
  criteria:
    touchdown_sink_rate_mps: {max: 1.0}               # flight_test.cpp's landing
    transition_max_abs_pitch_rate_deg_s: {max: 8.0}   # paper 5.2's still-air 5, relaxed for wind
    cruise_speed_error_mps: {max: 3.0}                # relaxed from the still-air 2 m/s
    cruise_height_error_m: {max: 8.0}                 # relaxed from the still-air 5 m
    final_state_of_charge: {min: 0.5}                 # energy left (still air: 0.65)
