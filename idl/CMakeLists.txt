# The DDS contract: fastddsgen turns the IDL files into C++ at build time (nothing
# generated is committed). -typeros2 gives ROS 2 type names
# (evtol_msgs::msg::dds_::SensorSample_) so ROS 2 tools can read the rt/ topics.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(EVTOL_IDL common sensor_sample actuator_command vehicle_state sim_control sim_status)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${gen_dir}/evtol_msgs)

set(idl_files)
set(gen_sources)
foreach(name IN LISTS EVTOL_IDL)
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    list(APPEND gen_sources ${gen_dir}/evtol_msgs/${name}${suffix})
  endforeach()
endforeach()

add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${FASTDDSGEN} -typeros2 -replace -d ${gen_dir}/evtol_msgs -I ${CMAKE_CURRENT_SOURCE_DIR}
          ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: generating the evtol_msgs types"
  VERBATIM)

# Generated code: no project warnings, included as system headers.
add_library(evtol_msgs ${gen_sources})
target_include_directories(evtol_msgs SYSTEM PUBLIC ${gen_dir})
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
add_library(evtol_dds dds_context.cpp)
target_include_directories(evtol_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_dds PUBLIC evtol_msgs spdlog::spdlog PRIVATE evtol_warnings)
target_compile_definitions(evtol_dds PRIVATE EVTOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
