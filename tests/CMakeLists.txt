include(GoogleTest)

# Test data paths are absolute so tests run from any directory (ctest or by hand).
set(EVTOL_TEST_DEFS
  EVTOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EVTOL_ANALYZE_EXE="$<TARGET_FILE:evtol_analyze>"
  EVTOL_FIT_CORRECTION_EXE="$<TARGET_FILE:evtol_fit_correction>"
  EVTOL_VPM_EXE="$<TARGET_FILE:evtol_vpm_tool>")

function(evtol_gtest name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE sim_core evtol_common evtol_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${EVTOL_TEST_DEFS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

evtol_gtest(unit_tests
  unit/atmosphere_test.cpp
  unit/rigid_body_test.cpp
  unit/config_node_test.cpp
  unit/airfoil_table_test.cpp
  unit/pitt_peters_inflow_test.cpp
  unit/rotor_test.cpp
  unit/blade_row_test.cpp
  unit/rotor_config_test.cpp
  unit/rotor_hinges_test.cpp
  unit/no_allocation_test.cpp
  unit/coupled_state_test.cpp
  unit/fast_atan2_test.cpp
  unit/prandtl_tip_loss_test.cpp
  unit/vortex_lattice_test.cpp
  unit/lattice_columns_test.cpp
  unit/lifting_surface_config_test.cpp
  unit/tilt_joint_test.cpp
  unit/landing_gear_test.cpp
  unit/fuselage_test.cpp
  unit/aircraft_test.cpp
  unit/evtol_analyze_cli_test.cpp
  unit/cli_test.cpp
  unit/sensor_models_test.cpp
  unit/turbulence_test.cpp
  unit/airframe_turbulence_test.cpp
  unit/turbulence_field_test.cpp
  unit/field_turbulence_test.cpp
  unit/wind_field_test.cpp
  unit/sensor_suite_test.cpp
  unit/pressure_air_data_gnss_test.cpp
  unit/simulation_test.cpp
  unit/divergence_guard_test.cpp
  unit/slipstream_test.cpp
  unit/correction_fit_test.cpp
  unit/lockstep_responder_test.cpp
  unit/battery_pack_test.cpp
  unit/electric_drive_test.cpp
  unit/powertrain_test.cpp
  unit/powertrain_faults_test.cpp
  unit/csv_row_test.cpp
)

evtol_gtest(validation_tests
  validation/gws_propeller_test.cpp
  validation/hover_rotor_test.cpp
  validation/annular_inflow_test.cpp
  validation/knight_hefner_test.cpp
  validation/uiuc_propeller_test.cpp
  validation/dynamic_inflow_test.cpp
  validation/paper_rotor_test.cpp
  validation/rotor_envelope_test.cpp
  validation/weber_brebner_wing_test.cpp
  validation/prowim_wing_test.cpp
  validation/trim_test.cpp
  validation/modes_test.cpp
  validation/gust_response_test.cpp
  validation/lateral_derivatives_test.cpp
  validation/propeller_propeller_test.cpp
  validation/interference_aircraft_test.cpp
  validation/prowim_propeller_wing_test.cpp
  validation/ground_effect_test.cpp
  validation/rotational_sampling_test.cpp
)

# The vortex-particle tool (its own library: OpenMP).
evtol_gtest(vpm_tests unit/vpm_particle_test.cpp validation/vpm_ring_test.cpp validation/vpm_rotor_test.cpp
  unit/evtol_vpm_cli_test.cpp)
target_link_libraries(vpm_tests PRIVATE evtol_vpm)

# Benchmarks build with the project but are not tests (never run by ctest).
add_executable(vpm_benchmark benchmarks/vpm_benchmark.cpp)
target_link_libraries(vpm_benchmark PRIVATE evtol_vpm evtol_warnings benchmark::benchmark)

evtol_gtest(controller_tests unit/flight_controller_test.cpp validation/coordinated_turn_test.cpp)
target_link_libraries(controller_tests PRIVATE evtol_fcs)

# Campaigns (campaign/): the library without flying, and evtol_campaign flying the hover hop's
# 20-run campaign, its shards merged, its report in headless Chromium.
evtol_gtest(campaign_tests unit/campaign_spec_test.cpp integration/campaign_test.cpp)
target_link_libraries(campaign_tests PRIVATE evtol_campaign_core)
target_compile_definitions(campaign_tests PRIVATE EVTOL_CAMPAIGN_EXE="$<TARGET_FILE:evtol_campaign>")
add_dependencies(campaign_tests evtol_campaign)

add_executable(rotor_benchmark benchmarks/rotor_benchmark.cpp)
target_link_libraries(rotor_benchmark PRIVATE sim_core evtol_warnings benchmark::benchmark)
target_compile_definitions(rotor_benchmark PRIVATE ${EVTOL_TEST_DEFS})
# What the sim runs frame after frame in the flown paper profile (tools/bench/flight_instructions.sh).
add_executable(turbulence_benchmark benchmarks/turbulence_benchmark.cpp)
target_link_libraries(turbulence_benchmark PRIVATE sim_core evtol_common evtol_warnings benchmark::benchmark)
target_compile_definitions(turbulence_benchmark PRIVATE ${EVTOL_TEST_DEFS})

add_executable(flight_benchmark benchmarks/flight_benchmark.cpp)
target_link_libraries(flight_benchmark PRIVATE sim_core evtol_fcs evtol_warnings benchmark::benchmark)
target_compile_definitions(flight_benchmark PRIVATE ${EVTOL_TEST_DEFS})

# Protocol codecs (io_adapters, no DDS).
add_executable(codec_tests unit/mavlink_codec_test.cpp unit/mavlink_hil_test.cpp unit/mavlink_channel_map_test.cpp
  unit/serial_port_test.cpp unit/byte_link_test.cpp unit/impaired_link_test.cpp unit/hil_session_test.cpp unit/can_codec_test.cpp
  unit/socketcan_test.cpp unit/net_fdm_test.cpp unit/mcap_test.cpp
  unit/websocket_test.cpp unit/foxglove_protocol_test.cpp)
target_include_directories(codec_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(codec_tests PRIVATE evtol_mavlink_hil evtol_can evtol_flightgear evtol_recording evtol_monitor_ws evtol_serial util evtol_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(codec_tests PRIVATE ${EVTOL_TEST_DEFS})
gtest_discover_tests(codec_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# Tools the integration tests start as processes.
add_executable(evtol_echo_controller tools/evtol_echo_controller.cpp)
target_link_libraries(evtol_echo_controller PRIVATE evtol_common evtol_conversions evtol_warnings)

# Conversions and DDS profiles (link the DDS layer).
# SERIAL: each test runs with no other test beside it (ctest RUN_SERIAL).
function(evtol_node_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SERIAL" "" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE evtol_node evtol_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${EVTOL_TEST_DEFS}
    EVTOL_SIM_EXE="$<TARGET_FILE:evtol_sim>" EVTOL_ECHO_EXE="$<TARGET_FILE:evtol_echo_controller>")
  set(serial FALSE)
  if(arg_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL ${serial})
endfunction()

# Processes on loopback DDS (each test in its own domain).
evtol_node_gtest(node_tests unit/conversions_test.cpp unit/frame_policy_test.cpp unit/sim_control_handler_test.cpp
  unit/answer_window_test.cpp unit/frame_stats_test.cpp
  unit/qos_contract_test.cpp)
evtol_node_gtest(integration_tests integration/sim_node_test.cpp integration/ros_discovery_server_test.cpp
  integration/foreign_peer_test.cpp
  integration/powertrain_telemetry_test.cpp)
add_dependencies(integration_tests evtol_sim evtol_echo_controller)

# The whole flight: evtol_sim and evtol_stub over loopback DDS (each test its own domain).
evtol_node_gtest(flight_tests integration/flight_test.cpp integration/services_test.cpp
  integration/two_vehicles_test.cpp integration/arbitration_test.cpp integration/soak_test.cpp)
target_link_libraries(flight_tests PRIVATE evtol_recording)
target_compile_definitions(flight_tests PRIVATE EVTOL_STUB_EXE="$<TARGET_FILE:evtol_stub>"
    EVTOL_STUB_FC_EXE="$<TARGET_FILE:evtol_stub_fc>" EVTOL_ADAPTER_EXE="$<TARGET_FILE:mavlink_serial_adapter>"
    EVTOL_CAN_ADAPTER_EXE="$<TARGET_FILE:can_adapter>" EVTOL_RECORD_EXE="$<TARGET_FILE:evtol_record>")
add_dependencies(flight_tests evtol_sim evtol_stub evtol_stub_fc mavlink_serial_adapter can_adapter evtol_record
    evtol_monitor flightgear_bridge)

# The adapters between evtol_sim and a peer on the wire: node-mavlink (an independent
# implementation, installed in tests/peers by deploy/bootstrap.sh), a board on a
# pseudo-terminal, python-can with canmatrix (Debian packages).
find_program(EVTOL_NODE node)
if(NOT EVTOL_NODE)
  set(EVTOL_NODE "")
endif()
evtol_node_gtest(adapter_tests integration/mavlink_adapter_test.cpp integration/can_adapter_test.cpp
  integration/flightgear_bridge_test.cpp integration/px4_peer_test.cpp)
target_link_libraries(adapter_tests PRIVATE evtol_mavlink_hil evtol_serial)
target_compile_definitions(adapter_tests PRIVATE EVTOL_ADAPTER_EXE="$<TARGET_FILE:mavlink_serial_adapter>"
    EVTOL_CAN_ADAPTER_EXE="$<TARGET_FILE:can_adapter>" EVTOL_NODE_EXE="${EVTOL_NODE}"
    EVTOL_FG_BRIDGE_EXE="$<TARGET_FILE:flightgear_bridge>")
add_dependencies(adapter_tests evtol_sim evtol_echo_controller mavlink_serial_adapter can_adapter flightgear_bridge)
add_dependencies(unit_tests evtol_analyze evtol_fit_correction)

# Recording and replay (MCAP) as processes; @mcap/core and Foxglove's IDL/CDR decoders read
# the files (tests/peers).
evtol_node_gtest(recording_tests integration/record_replay_test.cpp)
target_link_libraries(recording_tests PRIVATE evtol_recording)
target_compile_definitions(recording_tests PRIVATE EVTOL_STUB_EXE="$<TARGET_FILE:evtol_stub>"
    EVTOL_RECORD_EXE="$<TARGET_FILE:evtol_record>" EVTOL_REPLAY_EXE="$<TARGET_FILE:evtol_replay>"
    EVTOL_NODE_EXE="${EVTOL_NODE}")
add_dependencies(recording_tests evtol_sim evtol_stub evtol_record evtol_replay)

# DDS Security: the bench's secure profiles judged by what each participant received.
evtol_node_gtest(security_tests integration/security_test.cpp)
target_compile_definitions(security_tests PRIVATE EVTOL_RECORD_EXE="$<TARGET_FILE:evtol_record>")
add_dependencies(security_tests evtol_sim evtol_echo_controller evtol_record)

# The live monitor: @foxglove/ws-protocol as the independent client, headless Chromium for
# the page (chromium, chromium-driver, python3-selenium from Debian).
evtol_node_gtest(monitor_tests integration/monitor_test.cpp)
target_compile_definitions(monitor_tests PRIVATE EVTOL_MONITOR_EXE="$<TARGET_FILE:evtol_monitor>"
    EVTOL_NODE_EXE="${EVTOL_NODE}")
add_dependencies(monitor_tests evtol_sim evtol_echo_controller evtol_monitor)

# Another vendor in the controller's seat: Eclipse Cyclone DDS, in C, from its own idlc run
# on idl/*.idl (tests/peers/cyclone), flies evtol_sim in lockstep. Without Cyclone
# (deploy/bootstrap.sh installs cyclonedds-dev and cyclonedds-tools) the tests say so and skip.
find_package(CycloneDDS 0.10 CONFIG QUIET)
# Serial: these compare whole lockstep flights byte for byte, and once, beside the rest of
# the suite on 2 cores, two flights differed. The likely cause, a test domain taken again
# while a killed test's processes still flew on it, is closed (tests/support/test_domain.h);
# they stay serial until they have been seen to pass beside the suite.
evtol_node_gtest(cyclone_tests integration/cyclone_peer_test.cpp SERIAL)
add_dependencies(cyclone_tests evtol_sim evtol_echo_controller evtol_stub)
target_compile_definitions(cyclone_tests PRIVATE EVTOL_STUB_EXE="$<TARGET_FILE:evtol_stub>")
if(CycloneDDS_FOUND)
  add_subdirectory(peers/cyclone)
  add_dependencies(cyclone_tests cyclone_controller cyclone_state_listener cyclone_stub)
  target_compile_definitions(cyclone_tests PRIVATE EVTOL_CYCLONE_CONTROLLER_EXE="$<TARGET_FILE:cyclone_controller>"
      EVTOL_CYCLONE_LISTENER_EXE="$<TARGET_FILE:cyclone_state_listener>"
      EVTOL_CYCLONE_STUB_EXE="$<TARGET_FILE:cyclone_stub>")
else()
  target_compile_definitions(cyclone_tests PRIVATE EVTOL_CYCLONE_CONTROLLER_EXE="" EVTOL_CYCLONE_LISTENER_EXE=""
      EVTOL_CYCLONE_STUB_EXE="")
endif()

# The front door, as a user meets it (tests/integration/*.sh): deterministic type
# generation, the run bit on every script a user is told to run, the installed package and
# a project built against it, the Debian package flying the hover hop, --help/--version.
set(front_door ${CMAKE_CURRENT_SOURCE_DIR}/integration)
add_test(NAME FrontDoor.IdlGenerationIsDeterministic
         COMMAND ${front_door}/idl_generation_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME FrontDoor.ScriptsCarryTheRunBit COMMAND ${front_door}/run_bits_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME FrontDoor.InstallAndBuildAConsumer
         COMMAND ${front_door}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME FrontDoor.DebianPackageFliesTheHop
         COMMAND ${front_door}/deb_hop_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME FrontDoor.EveryProgramAnswersHelpAndVersion
         COMMAND ${front_door}/program_flags_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(FrontDoor.ScriptsCarryTheRunBit PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(FrontDoor.IdlGenerationIsDeterministic FrontDoor.ScriptsCarryTheRunBit
                     FrontDoor.InstallAndBuildAConsumer FrontDoor.DebianPackageFliesTheHop
                     FrontDoor.EveryProgramAnswersHelpAndVersion PROPERTIES TIMEOUT 600)
# Both install the same build (cmake --install, cpack): one at a time.
set_tests_properties(FrontDoor.InstallAndBuildAConsumer FrontDoor.DebianPackageFliesTheHop
                     PROPERTIES RESOURCE_LOCK evtol_install)

# The layering rules on CMake's own link graph (tools/layering/deps_graph.py): no new
# forbidden edge, and a removed one leaves the script's list of known ones.
add_test(NAME Layering.NoNewForbiddenLinkEdge
         COMMAND ${PROJECT_SOURCE_DIR}/tools/layering/deps_graph.py --check --source ${PROJECT_SOURCE_DIR})
# The same for the folder-level include graph (tools/layering/include_graph.py).
add_test(NAME Layering.NoNewForbiddenIncludeOrFolderLoop
         COMMAND ${PROJECT_SOURCE_DIR}/tools/layering/include_graph.py --check --source ${PROJECT_SOURCE_DIR})
