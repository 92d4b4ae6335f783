# The wire side of HIL: protocol codecs as libraries (no DDS, tested on their own);
# the adapter processes arrive with the IO-adapter issue.
# Debian 12's libraries for the generic parts (deploy/bootstrap.sh installs them): zlib (the
# MCAP CRC), nlohmann::json and websocketpp with standalone asio (the monitor). GLOBAL: the
# tests link these libraries from tests/.
find_package(ZLIB REQUIRED GLOBAL)
find_package(nlohmann_json 3.11 REQUIRED GLOBAL)
find_package(websocketpp 0.8.2 REQUIRED GLOBAL)
find_path(ASIO_INCLUDE_DIR asio.hpp DOC "standalone asio (libasio-dev)" REQUIRED)
find_package(Threads REQUIRED)
add_library(evtol_mavlink mavlink/message.cpp mavlink/frame.cpp)
target_include_directories(evtol_mavlink PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_mavlink PRIVATE evtol_warnings)

# Sim samples -> HIL messages (needs the library's sample structs, not DDS).
add_library(evtol_mavlink_hil mavlink/hil_messages.cpp mavlink/hil_receiver.cpp mavlink/hil_session.cpp
            mavlink/channel_map.cpp)
target_link_libraries(evtol_mavlink_hil PUBLIC evtol_mavlink evtol_contract PRIVATE evtol_warnings)

# Byte links to a flight controller: raw serial ports (termios), the board end of a
# pseudo-terminal, TCP (PX4's simulator convention).
add_library(evtol_serial link/serial_port.cpp link/pty_link.cpp link/tcp_link.cpp link/udp_link.cpp
            link/open_link.cpp link/impaired_link.cpp)
target_include_directories(evtol_serial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_serial PRIVATE evtol_warnings)

# CAN: SLCAN codec and port, DBC files, HIL over CAN by the DBC's layout (no DDS).
add_library(evtol_can can/slcan.cpp can/slcan_port.cpp can/socketcan.cpp can/can_port.cpp can/dbc.cpp
            can/can_hil.cpp)
target_link_libraries(evtol_can PUBLIC evtol_contract evtol_serial PRIVATE evtol_warnings)

# FlightGear's native FDM packet (a rendering client's wire format; no DDS).
add_library(evtol_flightgear flightgear/net_fdm.cpp)
target_link_libraries(evtol_flightgear PUBLIC evtol_contract PRIVATE evtol_warnings)

# The adapter processes (the only part of io_adapters that links Fast DDS).
add_executable(mavlink_serial_adapter nodes/mavlink_adapter/mavlink_adapter.cpp)
target_link_libraries(mavlink_serial_adapter PRIVATE evtol_common evtol_mavlink_hil evtol_serial evtol_conversions evtol_warnings)
add_executable(can_adapter nodes/can_adapter/can_adapter.cpp)
target_link_libraries(can_adapter PRIVATE evtol_common evtol_can evtol_serial evtol_conversions evtol_warnings)
add_executable(flightgear_bridge nodes/flightgear_bridge/flightgear_bridge.cpp)
target_link_libraries(flightgear_bridge PRIVATE evtol_common evtol_flightgear evtol_serial evtol_conversions evtol_warnings)

# Recording: MCAP files (our writer and reader, no DDS) and the DDS sample codec.
add_library(evtol_recording recording/mcap_writer.cpp recording/mcap_reader.cpp)
target_include_directories(evtol_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_recording PUBLIC ZLIB::ZLIB PRIVATE evtol_warnings)  # mcap_format.h: zlib's crc32
add_executable(evtol_record nodes/evtol_record/evtol_record.cpp)
target_link_libraries(evtol_record PRIVATE evtol_common evtol_recording evtol_conversions evtol_warnings)
add_executable(evtol_replay nodes/evtol_replay/evtol_replay.cpp)
target_link_libraries(evtol_replay PRIVATE evtol_common evtol_recording evtol_conversions evtol_warnings)

# The live monitor: the Foxglove WebSocket protocol's messages (JSON by nlohmann::json, no
# sockets), its server on websocketpp with standalone asio (no DDS), and the page, embedded
# at configure time (monitor_page.h, not committed). websocketpp 0.8.2 does not compile as
# C++20 (constructors declared with template-ids; zaphoyd/websocketpp issues 991, 1068): its
# one user, foxglove_server.cpp, is built as C++17 on its own, and no header shows it.
set(monitor_gen ${CMAKE_CURRENT_BINARY_DIR}/generated/io_adapters/monitor)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/monitor/page/monitor.html monitor_html)
file(CONFIGURE OUTPUT ${monitor_gen}/monitor_page.h
     CONTENT "#pragma once\n// Generated from io_adapters/monitor/page/monitor.html at configure time.\nnamespace evtol::monitor {\ninline constexpr const char* kMonitorPage = R\"evtolpage(${monitor_html})evtolpage\";\n}\n" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/monitor/page/monitor.html)
add_library(evtol_monitor_server OBJECT monitor/foxglove_server.cpp)
set_target_properties(evtol_monitor_server PROPERTIES CXX_STANDARD 17)
target_include_directories(evtol_monitor_server PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(evtol_monitor_server SYSTEM PRIVATE ${ASIO_INCLUDE_DIR})
target_compile_definitions(evtol_monitor_server PRIVATE ASIO_STANDALONE _WEBSOCKETPP_CPP11_STL_)
target_link_libraries(evtol_monitor_server PRIVATE websocketpp::websocketpp Threads::Threads evtol_warnings)
add_library(evtol_monitor_ws monitor/json.cpp monitor/foxglove_protocol.cpp $<TARGET_OBJECTS:evtol_monitor_server>)
target_include_directories(evtol_monitor_ws PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(evtol_monitor_ws PRIVATE nlohmann_json::nlohmann_json Threads::Threads evtol_warnings)
add_executable(evtol_monitor nodes/evtol_monitor/evtol_monitor.cpp)
target_link_libraries(evtol_monitor PRIVATE evtol_common evtol_monitor_ws evtol_conversions evtol_warnings)

# The stub as a flight controller behind a MAVLink or CAN wire (no DDS): on the wire side,
# next to the adapters it talks to.
add_executable(evtol_stub_fc nodes/evtol_stub_fc/evtol_stub_fc.cpp)
target_link_libraries(evtol_stub_fc PRIVATE evtol_common evtol_fcs evtol_mavlink_hil evtol_can evtol_serial evtol_warnings)
