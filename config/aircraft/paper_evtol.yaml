# The paper's aircraft (Tables 1-4; DESIGN.md "The paper's aircraft"). Body FRD, origin
# at the CG. What the paper leaves open is our choice, from DESIGN.md's starting layout:
# hub positions (equal hover thrusts' centroid on the CG; directions alternate so the
# hover torques cancel), inertia (six 60 kg rotor units at their hubs, battery near the
# CG), the nacelle pivots (at the hubs: the discs turn about their centres), a tilt rate
# of 10 deg/s and a range of -10..95 deg (aft for the controller's differential-tilt
# yaw in hover), four landing-gear contacts 1.1 m below the CG (k 1e5 N/m per leg: 4.9 cm
# static sink; damping ratio 0.5; friction 0.5). The trim and modes of issue 3 will
# check this layout and change it where they say so.
# KNOWN LAYOUT PROBLEM (open): with DESIGN.md's rear hubs at z = -2.36 m the V-tail cuts
# the rear discs in hover (0.66-1.46 m from the hubs) and, the discs pivoting about
# their hubs, between about 15 and 75 deg of tilt. Raising the hubs to z = -2.9 m clears
# hover but not the transition, and makes the aircraft statically unstable at 80 m/s
# (M_w = +0.016 1/(m s)); the fix (pivots, tail position or rotor positions) must be
# redone with trim and modes. tests/unit/aircraft_test.cpp checks cruise clearance.
# Longitudinal stability: the wing root sits at x = 0 (not DESIGN.md's +0.35 m) and
# the V-tail at +2 deg incidence, so that fixed-wing flight trims on the ruddervators
# alone with every propeller pushing and the short period and slow mode are stable
# from 50 to 80 m/s (wings/paper_wing_vtail.yaml says why).
aircraft:
  name: paper_evtol
  mass_kg: 2000.0
  inertia_kgm2: {xx: 4100.0, yy: 7000.0, zz: 10500.0, xz: 0.0}
  # What a command may ask (idl/contract/command_limits.h; docs/hardening.md): a command
  # with any value outside is refused whole and counted against its writer, and the sim's
  # no-command policy applies; each rotor's tilt command within its joint's range_deg.
  #   rotor speed: 0..157 rad/s, the motor's 4500 rpm through the 3:1 gearbox (tip speed
  #   236 m/s, tip Mach 0.69 at sea level);
  #   collective: -10..50 deg, the stub's envelope (controllers/paper_evtol_stub.yaml) and
  #   the range the rotor's airfoil tables were read over with their post-stall extension;
  #   surfaces: +-25 deg, a plain flap's usual travel (our choice; the lattice is linear in
  #   deflection, so large deflections overstate the flap's lift).
  command_limits: {rotor_speed_radps: [0.0, 157.0], collective_deg: [-10.0, 50.0], surface_deflection_deg: [-25.0, 25.0]}
  # How fast the actuators follow their commands (our choice, as electromechanical actuators
  # of this class are specified; sim/actuator_faults.h): blade pitch 40 deg/s (the stub asks
  # up to 38 deg/s in the paper profile), control surfaces 80 deg/s. Rotor speed: the drives'
  # dynamics (powertrain below); tilt: each joint's rate_limit_deg_s.
  actuator_rates: {collective_deg_s: 40.0, surface_deflection_deg_s: 80.0}
  # Tilt versus airspeed (our choice; evtol_analyze trim uses it when --tilt-deg is not
  # given, the flight-control stub flies it). Tilting early makes the forward thrust
  # exceed the drag and the trim pitches the nose up (30 m/s at 10 deg of tilt: +10 deg
  # of pitch), so the nacelles stay up to 30 m/s and then follow the speed: the trimmed
  # pitch stays within 0-5 deg along the whole schedule (with interference on).
  tilt_schedule: {speed_mps: [0.0, 30.0, 35.0, 40.0, 45.0, 50.0, 55.0],
                  tilt_deg: [0.0, 0.0, 5.0, 15.0, 30.0, 60.0, 90.0]}
  # Aerodynamic interference (paper 4; sim_core/interference/interference.h). The
  # slipstream constants are the documented defaults of slipstream.h (nothing fitted).
  # The VPM correction (paper 4.4): the paper's rotor's table from our vortex-particle runs
  # (../interference/paper_rotor_vpm_correction.yaml, deploy/make_vpm_correction.sh) is not
  # switched on: the vortex-particle rotor it comes from gives 24-78 % more thrust than
  # this model's rotor near edgewise flight, its factors jump between neighbouring states
  # (0.45-1.33), and with it (feedforward re-trimmed) the back transition's pitch rate
  # reaches 5.8 deg/s (README, "VPM correction"). To fly with it:
  #   correction: {file: ../interference/paper_rotor_vpm_correction.yaml,
  #                outside: {fade_mu: 0.05, fade_alpha_s_deg: 15}}
  interference:
    propeller_wing: true
    propeller_tail: true
    propeller_propeller: true
    field_update: frame   # refreshed at each 20 ms frame's start, held over its 4 steps
    tail_surfaces: [vtail]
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
      name: outer_front_right
      rotor: ../rotors/paper_rotor.yaml
      direction: ccw
      hub_position_body_m: [0.8, 4, -1.1]
      tilt: {pivot_body_m: [0.8, 4, -1.1], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: outer_front_left
      rotor: ../rotors/paper_rotor.yaml
      direction: cw
      hub_position_body_m: [0.8, -4, -1.1]
      tilt: {pivot_body_m: [0.8, -4, -1.1], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: inner_front_right
      rotor: ../rotors/paper_rotor.yaml
      direction: cw
      hub_position_body_m: [3.05, 2, -1.2]
      tilt: {pivot_body_m: [3.05, 2, -1.2], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: inner_front_left
      rotor: ../rotors/paper_rotor.yaml
      direction: ccw
      hub_position_body_m: [3.05, -2, -1.2]
      tilt: {pivot_body_m: [3.05, -2, -1.2], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: rear_right
      rotor: ../rotors/paper_rotor.yaml
      direction: ccw
      hub_position_body_m: [-3.85, 2, -2.36]
      tilt: {pivot_body_m: [-3.85, 2, -2.36], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: rotor
      name: rear_left
      rotor: ../rotors/paper_rotor.yaml
      direction: cw
      hub_position_body_m: [-3.85, -2, -2.36]
      tilt: {pivot_body_m: [-3.85, -2, -2.36], axis_body: [0.0, -1.0, 0.0], range_deg: [-10.0, 95.0], rate_limit_deg_s: 10.0, time_constant_s: 0.05}
    - type: lifting_surfaces
      file: ../wings/paper_wing_vtail.yaml
    - type: fuselage
      file: ../fuselages/robin_like.yaml
    - type: landing_gear
      slip_speed_mps: 0.05
      contacts:
        - {position_body_m: [2.0, 1.0, 1.1], stiffness_npm: 1.0e5, damping_nspm: 7071.0, friction: 0.5}
        - {position_body_m: [2.0, -1.0, 1.1], stiffness_npm: 1.0e5, damping_nspm: 7071.0, friction: 0.5}
        - {position_body_m: [-1.5, 1.3, 1.1], stiffness_npm: 1.0e5, damping_nspm: 7071.0, friction: 0.5}
        - {position_body_m: [-1.5, -1.3, 1.1], stiffness_npm: 1.0e5, damping_nspm: 7071.0, friction: 0.5}
  # The electric powertrain (config/powertrain_config.h, components/powertrain.h; sizing in
  # docs/powertrain.md). One EMRAX 268 High Voltage motor per rotor through a 3:1 reduction
  # (hover: about 2900 rpm and 170 N m at the motor, inside its 95-96 % efficiency island;
  # the motor's 4500 rpm leaves the rotor 50 % of speed in hand), one 190s36p pack of
  # Molicel P42A cells: 798 V full (the motor's 800 V limit), about 684 V nominal, 151 Ah,
  # about 104 kWh; 6840 cells, 479 kg of cells.
  # Our choices, not from a datasheet: gear efficiency 0.97 (one planetary stage; suppliers
  # quote 0.96-0.98), drive efficiency 0.98 (the inverter at Letrika's light-load test
  # points, 0.979-0.980, EMRAX manual v5.4 p. 24), modulation 0.95, the drive's current limit
  # the motor's peak, a 2 Hz PI governor without torque feed-forward, and the rotor's own inertia: 5 blades of 0.228 m chord
  # over 1.37 m of span, an estimated 2.4 kg/m of composite blade (3.3 kg a blade) as slender
  # rods about the shaft, I = m (R^3 - r0^3) / (3 (R - r0)) = 2.7 kg m^2 each, 13.5 for five,
  # plus 1.5 for the hub: 15 kg m^2.
  powertrain:
    command: speed
    battery:
      cell: ../batteries/molicel_p42a.yaml
      series: 190
      parallel: 36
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
        regenerative: false
        torque_feedforward: false   # a plain PI governor: the speed droops as the load changes
