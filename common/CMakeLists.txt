# Program identity (version, commit, --help/--version), the data folder and the command line
# (cli.h): a leaf library every program links. evtol/build_info.h is written at build time (git commit).
set(build_info_h ${CMAKE_CURRENT_BINARY_DIR}/generated/evtol/build_info.h)
add_custom_target(evtol_build_info
  COMMAND ${CMAKE_COMMAND} -DOUT=${build_info_h} -DVERSION=${PROJECT_VERSION}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info_h}
  COMMENT "build info: version ${PROJECT_VERSION} and the git commit"
  VERBATIM)

# cli.h, every program's command line, is CLI11 (header-only; Debian's libcli11-dev 2.1.2):
# PUBLIC, so a program gets it through evtol_common.
find_package(CLI11 2.1 CONFIG REQUIRED)
add_library(evtol_common program_info.cpp)
add_dependencies(evtol_common evtol_build_info)
target_include_directories(evtol_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(evtol_common PUBLIC CLI11::CLI11 PRIVATE spdlog::spdlog evtol_warnings)
set_target_properties(evtol_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Strict YAML reading with errors naming file, key and expectation (config_node.h): the
# physics' config readers, the contract's actuator layout and the controller's files use it.
add_library(evtol_config config_node.cpp)
target_include_directories(evtol_config PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(evtol_config PUBLIC yaml-cpp PRIVATE evtol_warnings)
set_target_properties(evtol_config PROPERTIES POSITION_INDEPENDENT_CODE ON)
