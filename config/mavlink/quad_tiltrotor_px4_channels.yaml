# HIL_ACTUATOR_CONTROLS channel map for PX4 flying aircraft/quad_tiltrotor_px4.yaml
# (io_adapters/mavlink/channel_map.h; the PX4 set-up in docs/px4.md). PX4 puts output
# channel i in controls[i], motors 0..1 and servos -1..1 (pwm_out_sim), with the output
# functions its parameters assign:
#   PWM_MAIN_FUNC1..4  = 101..104  Motor1..4     -> rotors 0..3 (CA_ROTOR0..3: front right,
#                                                   rear left, front left, rear right)
#   PWM_MAIN_FUNC5..8  = 205..208  Servo5..8     -> the tilts TL0..TL3 of rotors 0..3
#   PWM_MAIN_FUNC9..11 = 201..203  Servo1..3     -> CS0 left aileron, CS1 right aileron,
#                                                   CS2 elevator (both elevator halves)
# (PX4 numbers servos in the order its tilt-rotor effectiveness adds them: the control
# surfaces first, then the tilts.) On a HITL board the same with HIL_ACT_FUNC1..11.
# Motors: throttle = control, 0..1 (a negative control is 0). Tilts: CA_SV_TLn_MINA -10 deg,
# MAXA 90 deg: -1 -> -10, +1 -> 90 deg (tilt = 40 + 50 u). Surfaces +-20 deg, trailing edge
# down positive (set CA_SV_CSn_REV where PX4's sense differs).
# Disarmed, PX4 sends every control 0: the motors stop, the tilts stay upright (0 deg, not
# the 40 deg a 0 reads as), the surfaces at 0.
channel_map:
  rotors: 4
  surfaces: 4
  channels:
    - {control: 0, drives: throttle, index: [0], scale: 1.0, offset: 0.0, min: 0.0, max: 1.0}
    - {control: 1, drives: throttle, index: [1], scale: 1.0, offset: 0.0, min: 0.0, max: 1.0}
    - {control: 2, drives: throttle, index: [2], scale: 1.0, offset: 0.0, min: 0.0, max: 1.0}
    - {control: 3, drives: throttle, index: [3], scale: 1.0, offset: 0.0, min: 0.0, max: 1.0}
    - {control: 4, drives: tilt_deg, index: [0], scale: 50.0, offset: 40.0, min: -10.0, max: 90.0, disarmed: 0.0}
    - {control: 5, drives: tilt_deg, index: [1], scale: 50.0, offset: 40.0, min: -10.0, max: 90.0, disarmed: 0.0}
    - {control: 6, drives: tilt_deg, index: [2], scale: 50.0, offset: 40.0, min: -10.0, max: 90.0, disarmed: 0.0}
    - {control: 7, drives: tilt_deg, index: [3], scale: 50.0, offset: 40.0, min: -10.0, max: 90.0, disarmed: 0.0}
    - {control: 8, drives: surface_deg, index: [1], scale: 20.0, offset: 0.0, min: -20.0, max: 20.0, disarmed: 0.0}
    - {control: 9, drives: surface_deg, index: [0], scale: 20.0, offset: 0.0, min: -20.0, max: 20.0, disarmed: 0.0}
    - {control: 10, drives: surface_deg, index: [2, 3], scale: 20.0, offset: 0.0, min: -20.0, max: 20.0, disarmed: 0.0}
  # Fixed pitch: the collective is the aircraft's 12 deg (its command_limits).
  defaults: {rotor_speed_radps: 0.0, throttle: 0.0, collective_deg: 12.0, tilt_deg: 0.0, surface_deg: 0.0}
