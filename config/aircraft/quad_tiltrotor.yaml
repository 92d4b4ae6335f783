# A second configuration (issue 3: "no C++ code knows how many rotors or surfaces"):
# a quad tilt-rotor with tandem wings and four of the paper's rotors at the wing tips,
# 1400 kg. Our own example layout, not a published aircraft: thrust centroid on the CG,
# diagonal rotors turning the same way so hover torques cancel, nacelles pivoting about
# their hubs at 10 deg/s.
aircraft:
  name: quad_tiltrotor
  mass_kg: 1400.0
  inertia_kgm2: {xx: 2600.0, yy: 3600.0, zz: 5800.0, xz: 0.0}
  # What a command may ask (idl/contract/command_limits.h; docs/hardening.md), as the paper
  # aircraft's, whose rotors it has: 0..157 rad/s (tip Mach 0.69), collective -10..50 deg,
  # surfaces +-25 deg; tilt within each joint's range_deg.
  command_limits: {rotor_speed_radps: [0.0, 157.0], collective_deg: [-10.0, 50.0], surface_deflection_deg: [-25.0, 25.0]}
  # How fast the actuators follow their commands (our choice; sim/actuator_faults.h): as the
  # paper aircraft's, and with no powertrain the rotor speed by 50 rad/s^2 (0 to hover speed
  # in 2 s).
  actuator_rates: {collective_deg_s: 40.0, surface_deflection_deg_s: 80.0, rotor_speed_radps_s: 50.0}
  # Tilt versus airspeed (our choice, keeping the trimmed pitch within about 10 deg
  # through the transition; evtol_analyze trim uses it when --tilt-deg is not given).
  tilt_schedule: {speed_mps: [0.0, 20.0, 30.0, 40.0, 50.0], tilt_deg: [0.0, 0.0, 30.0, 60.0, 90.0]}
  # Aerodynamic interference (paper 4; sim_core/interference/interference.h). The
  # slipstream constants are the documented defaults of slipstream.h (nothing fitted);
  # no VPM correction table (deploy/make_vpm_correction.sh shows how one is made for a rotor).
  # Both wings count as wings (the rear one sits in the front rotors' wakes).
  interference:
    propeller_wing: true
    propeller_tail: true
    propeller_propeller: true
    field_update: frame   # refreshed at each 20 ms frame's start, held over its 4 steps
    tail_surfaces: []
    slipstream: {contraction_length_over_r: 2.0, peak_offset_over_r0: 0.5, initial_spread_over_r0: 0.5,
                 tangential_spread_ratio: 1.0, spread_rate: 0.2241, swirl_width_over_rs: 0.6,
                 profile_drag_coefficient: 0.01,
                 coflow_spread: velocity_ratio}
    correction: none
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
      tilt: {pivot_body_m: [2.4, 3.3, -0.8], axis_body: [0.0, -1.0, 0.0], range_deg: [0.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: front_left
      rotor: ../rotors/paper_rotor.yaml
      direction: cw
      hub_position_body_m: [2.4, -3.3, -0.8]
      tilt: {pivot_body_m: [2.4, -3.3, -0.8], axis_body: [0.0, -1.0, 0.0], range_deg: [0.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: rear_right
      rotor: ../rotors/paper_rotor.yaml
      direction: cw
      hub_position_body_m: [-2.4, 3.8, -1.2]
      tilt: {pivot_body_m: [-2.4, 3.8, -1.2], axis_body: [0.0, -1.0, 0.0], range_deg: [0.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: rear_left
      rotor: ../rotors/paper_rotor.yaml
      direction: ccw
      hub_position_body_m: [-2.4, -3.8, -1.2]
      tilt: {pivot_body_m: [-2.4, -3.8, -1.2], axis_body: [0.0, -1.0, 0.0], range_deg: [0.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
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
