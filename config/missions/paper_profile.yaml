# The paper's whole flight (5.2, Fig. 21): take-off, climb, tilt transition, fixed-wing
# acceleration to the 80 m/s cruise, a heading change, deceleration, back-transition,
# descent and landing on the take-off point's field. Heights above the take-off point.
mission:
  name: paper_profile
  start: ground
  home_altitude_msl_m: 520   # the take-off point: the scenarios' origin (scenarios/paper_ground.yaml)
  legs:
    - {takeoff: {height_m: 30}}
    - {fly: {speed_mps: 0, height_m: 100, hold_s: 5}}
    - {fly: {speed_mps: 80, hold_s: 20}}
    - {fly: {heading_deg: 90, hold_s: 10}}
    - {fly: {speed_mps: 0, hold_s: 5}}
    - {land: {}}
