# HIL_ACTUATOR_CONTROLS channel map for the paper's aircraft (io_adapters/mavlink/channel_map.h):
# per-rotor collective and per-nacelle tilt (the flight-control stub yaws by differential
# collective and differential tilt, README "The flight-control stub"), the four surfaces.
# That is all 16 controls; the rotor speed has no channel and is held at the default
# 100 rad/s (150 m/s tip speed, the paper's constant-speed variable-pitch rotors) while armed.
# Controls 0-5: rotor i's collective (-1..1 -> -5..45 deg; cruise at 80 m/s needs 35.6 deg),
# controls 6-11: nacelle i's tilt (-1..1 -> -10..95 deg, the joint's range),
# controls 12-15: aileron right/left, ruddervator right/left (+-15 deg, the paper's limits).
channel_map:
  rotors: 6
  surfaces: 4
  channels:
    - {control: 0, drives: collective_deg, index: [0], scale: 25.0, offset: 20.0, min: -5.0, max: 45.0}
    - {control: 1, drives: collective_deg, index: [1], scale: 25.0, offset: 20.0, min: -5.0, max: 45.0}
    - {control: 2, drives: collective_deg, index: [2], scale: 25.0, offset: 20.0, min: -5.0, max: 45.0}
    - {control: 3, drives: collective_deg, index: [3], scale: 25.0, offset: 20.0, min: -5.0, max: 45.0}
    - {control: 4, drives: collective_deg, index: [4], scale: 25.0, offset: 20.0, min: -5.0, max: 45.0}
    - {control: 5, drives: collective_deg, index: [5], scale: 25.0, offset: 20.0, min: -5.0, max: 45.0}
    - {control: 6, drives: tilt_deg, index: [0], scale: 52.5, offset: 42.5, min: -10.0, max: 95.0}
    - {control: 7, drives: tilt_deg, index: [1], scale: 52.5, offset: 42.5, min: -10.0, max: 95.0}
    - {control: 8, drives: tilt_deg, index: [2], scale: 52.5, offset: 42.5, min: -10.0, max: 95.0}
    - {control: 9, drives: tilt_deg, index: [3], scale: 52.5, offset: 42.5, min: -10.0, max: 95.0}
    - {control: 10, drives: tilt_deg, index: [4], scale: 52.5, offset: 42.5, min: -10.0, max: 95.0}
    - {control: 11, drives: tilt_deg, index: [5], scale: 52.5, offset: 42.5, min: -10.0, max: 95.0}
    - {control: 12, drives: surface_deg, index: [0], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
    - {control: 13, drives: surface_deg, index: [1], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
    - {control: 14, drives: surface_deg, index: [2], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
    - {control: 15, drives: surface_deg, index: [3], scale: 15.0, offset: 0.0, min: -15.0, max: 15.0}
  defaults: {rotor_speed_radps: 100.0, collective_deg: 0.0, tilt_deg: 0.0, surface_deg: 0.0}
