# The physics library: Eigen, yaml-cpp and spdlog only. Never Fast DDS, sockets or
# clocks (DESIGN.md, layer 1).
# The standard relations the physics and the wire codecs share: ISA, WGS-84 flat-Earth
# geodesy, the pitot-static relations (and sim_core/math, header-only). No aircraft in it.
add_library(evtol_environment environment/atmosphere.cpp environment/geodesy.cpp)
target_include_directories(evtol_environment PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(evtol_environment PUBLIC Eigen3::Eigen PRIVATE evtol_warnings)
set_target_properties(evtol_environment PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(sim_core
  dynamics/rigid_body.cpp
  aero/airfoil_table.cpp
  aero/post_stall.cpp
  config/airfoil_loader.cpp
  components/annular_inflow.cpp
  components/pitt_peters_inflow.cpp
  components/rotor.cpp
  components/blade_row_avx2.cpp
  components/lattice_columns_avx2.cpp
  aero/packed_section_tables.cpp
  components/ground_effect.cpp
  components/vortex_lattice.cpp
  components/tilt_joint.cpp
  components/landing_gear.cpp
  components/fuselage.cpp
  aircraft/aircraft.cpp
  environment/turbulence_scales.cpp
  environment/isotropic_spectrum.cpp
  environment/turbulence_field.cpp
  environment/turbulence_point.cpp
  environment/airframe_turbulence.cpp
  environment/field_turbulence.cpp
  environment/wind_field.cpp
  aircraft/aircraft_config.cpp aircraft/cg_shift.cpp
  config/rotor_config.cpp
  config/lifting_surface_config.cpp
  config/fuselage_config.cpp
  components/rotor_steady.cpp
  analysis/trim.cpp
  analysis/averaged_dynamics.cpp
  analysis/modes.cpp
  config/sensor_config.cpp
  sensors/gnss.cpp
  sensors/sensor_faults.cpp
  sensors/sensor_suite.cpp
  sim/actuator_faults.cpp
  sim/divergence_guard.cpp
  sim/fault_script.cpp
  sim/scenario.cpp
  sim/simulation.cpp
  sim/state_log.cpp
  interference/slipstream.cpp
  interference/interference.cpp
  interference/correction_fit.cpp
  interference/propeller_wing.cpp
  components/powertrain.cpp
  components/battery_pack.cpp
  components/electric_drive.cpp
  config/battery_config.cpp
  config/motor_config.cpp
  config/powertrain_config.cpp
)
# The AVX2 kernels' files set `#pragma GCC target("avx2,fma")`, which would reach every file
# after them in a unity batch: they compile on their own.
set_source_files_properties(components/blade_row_avx2.cpp components/lattice_columns_avx2.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(sim_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(sim_core
  PUBLIC evtol_contract evtol_environment evtol_config Eigen3::Eigen yaml-cpp spdlog::spdlog
  PRIVATE evtol_warnings)

add_executable(evtol_analyze apps/evtol_analyze.cpp apps/analysis_table.cpp apps/rotor_analysis.cpp
  apps/wing_analysis.cpp apps/slipstream_analysis.cpp apps/pulse_analysis.cpp apps/plot_python.cpp)
target_link_libraries(evtol_analyze PRIVATE evtol_common sim_core evtol_warnings)
# `slipstream --png` and `pulse --png` run tools/plots/*.py from the data folder
# (evtol::program::data_dir(): the installed share/evtol or the source tree).

add_executable(evtol_fit_correction apps/evtol_fit_correction.cpp)
target_link_libraries(evtol_fit_correction PRIVATE evtol_common sim_core evtol_warnings)

# The vortex-particle wake tool (offline, paper 3.1 and 4.4): threads through OpenMP,
# kept out of the real-time library.
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(evtol_vpm vpm/particle_field.cpp vpm/vpm_rotor.cpp vpm/vpm_config.cpp)
target_link_libraries(evtol_vpm PUBLIC sim_core OpenMP::OpenMP_CXX PRIVATE evtol_warnings)
# The particle kernel: sqrt without errno handling lets `omp simd` vectorise the loop
# (the arguments are never negative), -O3 unrolls it: 2.3x the interactions per second of
# the plain -O2 build (vpm_benchmark). Results stay bit-reproducible for a given build.
set_source_files_properties(vpm/particle_field.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-O3")

add_executable(evtol_vpm_tool apps/evtol_vpm.cpp apps/plot_python.cpp)
set_target_properties(evtol_vpm_tool PROPERTIES OUTPUT_NAME evtol_vpm)
target_link_libraries(evtol_vpm_tool PRIVATE evtol_common evtol_vpm evtol_warnings)

# The simulation node (DDS side): the sim's node (lockstep, realtime, SimControl, status),
# linked by evtol_sim alone.
add_library(evtol_node node/sim_node.cpp node/frame_policy.cpp node/sim_control_handler.cpp node/peer_list.cpp
            node/frame_stats.cpp node/rejection_table.cpp)
target_link_libraries(evtol_node PUBLIC sim_core evtol_conversions PRIVATE evtol_warnings)

add_executable(evtol_sim node/evtol_sim.cpp)
target_link_libraries(evtol_sim PRIVATE evtol_common evtol_node evtol_warnings)
