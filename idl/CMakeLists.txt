# The DDS contract: fastddsgen turns the IDL files into C++ at build time (nothing
# generated is committed). The registered type names are the IDL's scoped names
# (evtol_msgs::msg::SensorSample), what any conforming IDL compiler gives (idl/README.md).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(EVTOL_IDL common sensor_sample actuator_command vehicle_state sim_control sim_status powertrain_state)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${gen_dir}/evtol_msgs)

# One fastddsgen call per IDL file, each with a scratch folder of its own, each output
# checked for every type its IDL declares (generate_types.cmake says why).
set(idl_files)
set(gen_sources)
foreach(name IN LISTS EVTOL_IDL)
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND idl_files ${idl})
  set(outputs)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    list(APPEND outputs ${gen_dir}/evtol_msgs/${name}${suffix})
  endforeach()
  list(APPEND gen_sources ${outputs})
  # An IDL's generated code depends on the files it includes (all include common.idl).
  set(deps ${idl} ${CMAKE_CURRENT_SOURCE_DIR}/generate_types.cmake)
  if(NOT name STREQUAL "common")
    list(APPEND deps ${CMAKE_CURRENT_SOURCE_DIR}/common.idl)
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN} -DIDL=${idl} -DINCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
            -DOUT_DIR=${gen_dir}/evtol_msgs -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/fastddsgen/${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_types.cmake
    DEPENDS ${deps}
    COMMENT "fastddsgen: ${name}.idl"
    VERBATIM)
endforeach()

# Generated code: no project warnings, included as system headers.
add_library(evtol_msgs ${gen_sources})
target_include_directories(evtol_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${gen_dir}>)
target_link_libraries(evtol_msgs PUBLIC fastrtps fastcdr)
set_target_properties(evtol_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The IDL text itself, for recordings that carry their schema (MCAP "omgidl" schemas):
# evtol_msgs/idl_text.h, one string per file, regenerated when an IDL file changes.
set(idl_text "// Generated from idl/*.idl at configure time; not committed.\n#pragma once\nnamespace evtol_msgs::idl_text {\n")
foreach(name IN LISTS EVTOL_IDL)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl text)
  string(APPEND idl_text "inline constexpr const char* ${name} = R\"evtolidl(${text})evtolidl\";\n")
endforeach()
string(APPEND idl_text "}  // namespace evtol_msgs::idl_text\n")
file(CONFIGURE OUTPUT ${gen_dir}/evtol_msgs/idl_text.h CONTENT "${idl_text}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl_files})

# Participant, topic and QoS helper (our code, warnings on).
# tinyxml2 (Fast DDS's own XML parser, libtinyxml2-dev): the profiles file is read once with it
# first, so that malformed XML is refused naming its line (Fast DDS's loader does not say).
find_package(tinyxml2 REQUIRED CONFIG)
add_library(evtol_dds dds_context.cpp sample_guard.cpp qos_contract.cpp)
target_include_directories(evtol_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_dds PUBLIC evtol_msgs spdlog::spdlog PRIVATE evtol_common tinyxml2::tinyxml2 evtol_warnings)

# The contract's plain types (contract/*.h: sensor frame, controls, vehicle truth, loads,
# actuator layout), shared by the physics, the controller, the codecs and every node; no DDS.
add_library(evtol_contract contract/actuator_layout.cpp contract/command_limits.cpp)
target_include_directories(evtol_contract PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(evtol_contract PUBLIC evtol_environment evtol_config PRIVATE evtol_warnings)
set_target_properties(evtol_contract PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The contract types <-> DDS samples, which every DDS program needs.
add_library(evtol_conversions conversions.cpp)
target_link_libraries(evtol_conversions PUBLIC evtol_contract evtol_dds PRIVATE evtol_warnings)
