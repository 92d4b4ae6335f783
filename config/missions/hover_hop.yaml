# A short hop: take-off to 20 m, a 3 s hover, landing. For a quick check of a setup
# (and the realtime integration test): about 40 s of flight.
mission:
  name: hover_hop
  start: ground
  legs:
    - {takeoff: {height_m: 20}}
    - {fly: {hold_s: 3}}
    - {land: {}}
