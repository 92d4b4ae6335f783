# A short hop: take-off to 20 m, a 3 s hover, landing. For a quick check of a setup
# (and the realtime integration test): about 40 s of flight.
mission:
  name: hover_hop
  start: ground
  home_altitude_msl_m: 520   # the take-off point: the scenarios' origin (scenarios/paper_ground.yaml)
  legs:
    - {takeoff: {height_m: 20}}
    - {fly: {hold_s: 3}}
    - {land: {}}
