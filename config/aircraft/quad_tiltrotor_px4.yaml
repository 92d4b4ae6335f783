# The quad tilt-rotor of quad_tiltrotor.yaml (the same airframe, rotors, wings and
# fuselage) with fixed-pitch rotors driven by throttle, as PX4 flies a VTOL tilt-rotor:
# each motor's throttle 0..1 is its drive's duty (components/electric_drive.h), the rotor
# speed follows from the motor against the rotor's torque, the blade pitch is fixed.
# The rotors are in the order of PX4's quad-X tilt-rotor (airframe
# 13030_generic_vtol_quad_tiltrotor: CA_ROTOR0 front right CCW, 1 rear left CCW, 2 front
# left CW, 3 rear right CW), so that PX4's Motor1..4 are rotors 0..3 here; the tilt range is
# -10..90 deg (PX4: CA_SV_TLn_MINA -10, MAXA 90: yaw by differential tilt either way in
# hover). docs/px4.md has the whole PX4 set-up.
# Our example layout, not a published aircraft.
aircraft:
  name: quad_tiltrotor_px4
  mass_kg: 1400.0
  inertia_kgm2: {xx: 2600.0, yy: 3600.0, zz: 5800.0, xz: 0.0}
  # Fixed pitch: the collective is 12 deg and nothing else (a command must say 12 deg, or
  # it is refused). At 12 deg the rotor hovers this aircraft at about 89 rad/s (343 kg a
  # rotor: 3430 N, evtol_analyze rotor at 100 rad/s gives 4307 N) and the motors' peak
  # torque (1516 N m at the rotor) turns it to about 140 rad/s, 2.4 times the hover
  # thrust; the speed limit is the paper rotor's 157 rad/s (tip Mach 0.69).
  command_limits: {rotor_speed_radps: [0.0, 157.0], collective_deg: [12.0, 12.0], surface_deflection_deg: [-25.0, 25.0]}
  # The drives set how fast the rotor speed follows the throttle; surfaces as the paper
  # aircraft's (80 deg/s); the collective is fixed.
  actuator_rates: {collective_deg_s: 40.0, surface_deflection_deg_s: 80.0}
  tilt_schedule: {speed_mps: [0.0, 20.0, 30.0, 40.0, 50.0], tilt_deg: [0.0, 0.0, 30.0, 60.0, 90.0]}
  interference:
    propeller_wing: true
    propeller_tail: true
    propeller_propeller: true
    field_update: frame
    tail_surfaces: []
    slipstream: {contraction_length_over_r: 2.0, peak_offset_over_r0: 0.5, initial_spread_over_r0: 0.5,
                 tangential_spread_ratio: 1.0, spread_rate: 0.2241, swirl_width_over_rs: 0.6,
                 profile_drag_coefficient: 0.01,
                 coflow_spread: velocity_ratio}
    correction: none
  # The powertrain (sizing: docs/px4.md): the paper aircraft's EMRAX 268 HV motors through
  # 3:1, regenerative drives (an ESC with active braking: PX4's attitude control needs the
  # rotors to slow as fast as they speed up), and a 190s20p pack of Molicel P42A cells: 798 V
  # full, 84 Ah, about 59 kWh, 3800 cells (266 kg). Hover: throttle about 0.68, 93 rad/s,
  # about 230 kW, 320 A (16 A a cell of the cell's 45 A); full throttle about 1.3 times the
  # hover thrust before the pack's current limit.
  powertrain:
    command: throttle
    battery:
      cell: ../batteries/molicel_p42a.yaml
      series: 190
      parallel: 20
      initial_soc: 1.0
      temperature_c: 25
    drives:
      - rotors: all
        motor: ../motors/emrax_268_hv.yaml
        gear_ratio: 3.0
        gear_efficiency: 0.97
        drive_efficiency: 0.98
        max_modulation: 0.95
        drive_max_current_a: 306.2
        speed_bandwidth_hz: 2.0
        rotor_inertia_kgm2: 15.0
        regenerative: true
        torque_feedforward: false
  # Ground effect (sim_core/components/ground_effect.h, docs/model/ground_effect.md): the
  # rotors' inflow by Hayden's fit (induced power at constant thrust, from flight tests;
  # or cheeseman_bennett, or off), the lattice's mirror image below h/b 1.5 (or off).
  ground_effect: {rotors: hayden, wing: image}
  components:
    - type: rotor
      name: front_right
      rotor: ../rotors/paper_rotor.yaml
      direction: ccw
      hub_position_body_m: [2.4, 3.3, -0.8]
      tilt: {pivot_body_m: [2.4, 3.3, -0.8], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 90.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: rear_left
      rotor: ../rotors/paper_rotor.yaml
      direction: ccw
      hub_position_body_m: [-2.4, -3.8, -1.2]
      tilt: {pivot_body_m: [-2.4, -3.8, -1.2], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 90.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: front_left
      rotor: ../rotors/paper_rotor.yaml
      direction: cw
      hub_position_body_m: [2.4, -3.3, -0.8]
      tilt: {pivot_body_m: [2.4, -3.3, -0.8], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 90.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: rear_right
      rotor: ../rotors/paper_rotor.yaml
      direction: cw
      hub_position_body_m: [-2.4, 3.8, -1.2]
      tilt: {pivot_body_m: [-2.4, 3.8, -1.2], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 90.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: lifting_surfaces
      file: ../wings/quad_tiltrotor_wings.yaml
    - type: fuselage
      file: ../fuselages/robin_like.yaml
    - type: landing_gear
      slip_speed_mps: 0.05
      contacts:
        - {position_body_m: [1.8, 0.9, 1.0], stiffness_npm: 8.0e4, damping_nspm: 5300.0, friction: 0.5}
        - {position_body_m: [1.8, -0.9, 1.0], stiffness_npm: 8.0e4, damping_nspm: 5300.0, friction: 0.5}
        - {position_body_m: [-1.8, 0.9, 1.0], stiffness_npm: 8.0e4, damping_nspm: 5300.0, friction: 0.5}
        - {position_body_m: [-1.8, -0.9, 1.0], stiffness_npm: 8.0e4, damping_nspm: 5300.0, friction: 0.5}
