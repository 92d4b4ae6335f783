# HIL_ACTUATOR_CONTROLS channel map for the paper's aircraft (io_adapters/mavlink/channel_map.h):
# a collective-and-tilt layout (the paper's rotors vary pitch and RPM; all six tilt together).
# Controls 0-5: each rotor's collective (-1..1 -> -5..35 deg), control 6: common rotor speed
# (-1..1 -> 70..130 rad/s, 105-195 m/s tip speed), control 7: common tilt (-1..1 -> 0..90 deg),
# controls 8-11: aileron right/left, ruddervator right/left (+-15 deg, the paper's limits).
channel_map:
  rotors: 6
  surfaces: 4
  channels:
    - {control: 0, drives: collective_deg, index: [0], scale: 20.0, offset: 15.0, min: -5.0, max: 35.0}
    - {control: 1, drives: collective_deg, index: [1], scale: 20.0, offset: 15.0, min: -5.0, max: 35.0}
    - {control: 2, drives: collective_deg, index: [2], scale: 20.0, offset: 15.0, min: -5.0, max: 35.0}
    - {control: 3, drives: collective_deg, index: [3], scale: 20.0, offset: 15.0, min: -5.0, max: 35.0}
    - {control: 4, drives: collective_deg, index: [4], scale: 20.0, offset: 15.0, min: -5.0, max: 35.0}
    - {control: 5, drives: collective_deg, index: [5], scale: 20.0, offset: 15.0, min: -5.0, max: 35.0}
    - {control: 6, drives: rotor_speed_radps, index: all, scale: 30.0, offset: 100.0, min: 70.0, max: 130.0}
    - {control: 7, drives: tilt_deg, index: all, scale: 45.0, offset: 45.0, min: 0.0, max: 90.0}
    - {control: 8, drives: surface_deg, index: [0], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
    - {control: 9, drives: surface_deg, index: [1], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
    - {control: 10, drives: surface_deg, index: [2], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
    - {control: 11, drives: surface_deg, index: [3], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
  defaults: {rotor_speed_radps: 0.0, collective_deg: 0.0, tilt_deg: 0.0, surface_deg: 0.0}
