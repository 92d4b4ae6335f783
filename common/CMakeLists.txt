# Program identity (version, commit, --help/--version) and the data folder: a leaf
# library every program links. evtol/build_info.h is written at build time (git commit).
set(build_info_h ${CMAKE_CURRENT_BINARY_DIR}/generated/evtol/build_info.h)
add_custom_target(evtol_build_info
  COMMAND ${CMAKE_COMMAND} -DOUT=${build_info_h} -DVERSION=${PROJECT_VERSION}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info_h}
  COMMENT "build info: version ${PROJECT_VERSION} and the git commit"
  VERBATIM)

add_library(evtol_common program_info.cpp)
add_dependencies(evtol_common evtol_build_info)
target_include_directories(evtol_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(evtol_common PRIVATE spdlog::spdlog evtol_warnings)
set_target_properties(evtol_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
