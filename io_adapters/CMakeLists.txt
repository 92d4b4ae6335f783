# The wire side of HIL: protocol codecs as libraries (no DDS, tested on their own);
# the adapter processes arrive with the IO-adapter issue.
add_library(evtol_mavlink mavlink/message.cpp mavlink/frame.cpp)
target_include_directories(evtol_mavlink PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_mavlink PRIVATE evtol_warnings)

# Sim samples -> HIL messages (needs the library's sample structs, not DDS).
add_library(evtol_mavlink_hil mavlink/hil_messages.cpp mavlink/channel_map.cpp)
target_link_libraries(evtol_mavlink_hil PUBLIC evtol_mavlink sim_core PRIVATE evtol_warnings)

# Raw serial ports (termios) for the adapters.
add_library(evtol_serial serial/serial_port.cpp)
target_include_directories(evtol_serial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_serial PRIVATE evtol_warnings)
