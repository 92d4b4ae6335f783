# libFuzzer targets for the parsers of untrusted input (MAVLink, SLCAN, DBC, MCAP, the
# monitor's client messages, every DDS sample's CDR). A build of their own with clang (tests/fuzz/run_fuzz.sh),
# compiled from the parsers' sources alone so the rest of the project does not need clang:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.20)
project(evtol_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(ZLIB REQUIRED)  # the MCAP CRC
find_package(nlohmann_json 3.11 REQUIRED)  # the monitor's JSON
set(flags -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
function(evtol_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${root})
  target_compile_options(${name} PRIVATE ${flags})
  target_link_options(${name} PRIVATE ${flags})
endfunction()
evtol_fuzzer(mavlink_parser_fuzz mavlink_parser_fuzz.cpp ${root}/io_adapters/mavlink/frame.cpp
             ${root}/io_adapters/mavlink/message.cpp)
evtol_fuzzer(slcan_parser_fuzz slcan_parser_fuzz.cpp ${root}/io_adapters/can/slcan.cpp)
evtol_fuzzer(dbc_parser_fuzz dbc_parser_fuzz.cpp ${root}/io_adapters/can/dbc.cpp)
evtol_fuzzer(mcap_parser_fuzz mcap_parser_fuzz.cpp ${root}/io_adapters/recording/mcap_reader.cpp)
target_link_libraries(mcap_parser_fuzz PRIVATE ZLIB::ZLIB)
evtol_fuzzer(foxglove_parser_fuzz foxglove_parser_fuzz.cpp ${root}/io_adapters/monitor/foxglove_protocol.cpp
             ${root}/io_adapters/monitor/json.cpp)
target_link_libraries(foxglove_parser_fuzz PRIVATE nlohmann_json::nlohmann_json)

# Any bytes as each topic's sample payload, through the readers' guard and the contract's
# conversions (idl/sample_guard.h, idl/conversions.h). The DDS types are generated here from
# idl/ as the main build does (idl/generate_types.cmake), so this build stands alone.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_sources)
foreach(name common sensor_sample actuator_command vehicle_state sim_control sim_status powertrain_state)
  set(outputs ${gen}/evtol_msgs/${name}.cxx ${gen}/evtol_msgs/${name}PubSubTypes.cxx
              ${gen}/evtol_msgs/${name}.h ${gen}/evtol_msgs/${name}PubSubTypes.h)
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN} -DIDL=${root}/idl/${name}.idl -DINCLUDE_DIR=${root}/idl
            -DOUT_DIR=${gen}/evtol_msgs -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/fastddsgen/${name}
            -P ${root}/idl/generate_types.cmake
    DEPENDS ${root}/idl/${name}.idl ${root}/idl/common.idl ${root}/idl/generate_types.cmake VERBATIM)
  list(APPEND gen_sources ${gen}/evtol_msgs/${name}.cxx ${gen}/evtol_msgs/${name}PubSubTypes.cxx)
endforeach()
evtol_fuzzer(cdr_parser_fuzz cdr_parser_fuzz.cpp ${gen_sources} ${root}/idl/sample_guard.cpp
             ${root}/idl/conversions.cpp ${root}/idl/contract/actuator_layout.cpp ${root}/idl/contract/command_limits.cpp
             ${root}/common/config_node.cpp)
target_include_directories(cdr_parser_fuzz SYSTEM PRIVATE ${gen})
target_link_libraries(cdr_parser_fuzz PRIVATE fastrtps fastcdr yaml-cpp spdlog::spdlog Eigen3::Eigen)
