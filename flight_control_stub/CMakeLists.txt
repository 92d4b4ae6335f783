# The flight-control stub: a library with no DDS, sockets or clocks (DESIGN.md, layer
# 2), its in-process runner, and (node/) the DDS participant around it.
add_library(evtol_fcs estimator.cpp controller_config.cpp mission.cpp flight_controller.cpp controller_log.cpp
            progress_log.cpp)
target_include_directories(evtol_fcs PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(evtol_fcs PUBLIC sim_core PRIVATE evtol_warnings)

add_executable(evtol_fly apps/evtol_fly.cpp)
target_link_libraries(evtol_fly PRIVATE evtol_common evtol_fcs evtol_warnings)

# The DDS participant around the library (the only part of the stub that links Fast DDS).
add_executable(evtol_stub node/evtol_stub.cpp)
target_link_libraries(evtol_stub PRIVATE evtol_common evtol_fcs evtol_conversions evtol_warnings)

# The stub as a flight controller behind a wire (MAVLink HIL; io_adapters/): no DDS.
