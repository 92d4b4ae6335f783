# What `cmake --install build --prefix P` installs, and the Debian package CPack makes of it:
#   P/bin/                          the programs
#   P/share/evtol/config/           the shipped configs (aircraft, scenarios, DDS profiles...)
#   P/share/evtol/idl/              the IDL files of the DDS contract
#   P/share/evtol/tools/plots/      the plot scripts the programs run
#   P/share/evtol/deploy/           the bench scripts the services run
#   P/lib/systemd/system/           the bench services, pointing at P (evtol.env next to them)
#   P/include/evtol/, P/lib/, P/lib/cmake/evtol/   the libraries and find_package(evtol)
# Installed programs find P/share/evtol from their own location (common/program_info.h).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(EVTOL_PROGRAMS
  evtol_sim evtol_analyze evtol_fit_correction evtol_vpm_tool
  evtol_stub evtol_stub_fc evtol_fly evtol_campaign
  mavlink_serial_adapter can_adapter flightgear_bridge evtol_record evtol_replay evtol_monitor)
install(TARGETS ${EVTOL_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

set(evtol_data ${CMAKE_INSTALL_DATADIR}/evtol)
install(DIRECTORY config/ DESTINATION ${evtol_data}/config COMPONENT runtime)
file(GLOB EVTOL_IDL_FILES ${PROJECT_SOURCE_DIR}/idl/*.idl)
install(FILES ${EVTOL_IDL_FILES} DESTINATION ${evtol_data}/idl COMPONENT runtime)
install(DIRECTORY tools/plots/ DESTINATION ${evtol_data}/tools/plots COMPONENT runtime
        FILES_MATCHING PATTERN "*.py")
install(PROGRAMS deploy/discovery_server.sh DESTINATION ${evtol_data}/deploy COMPONENT runtime)

# The services: the checkout's units (deploy/systemd/) with the build-tree paths replaced by
# the installed ones at install time, so `--prefix P` and the package's /usr both hold.
install(CODE "
  set(EVTOL_UNIT_SOURCE \"${PROJECT_SOURCE_DIR}/deploy/systemd\")
  set(EVTOL_UNIT_STAGE \"${PROJECT_BINARY_DIR}/systemd_units\")
  set(EVTOL_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
  set(EVTOL_DATA \"${evtol_data}\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/install_units.cmake\")
" COMPONENT runtime)

# The libraries a consumer builds against: find_package(evtol) gives evtol::sim_core (the
# physics), evtol::msgs (the DDS types) and evtol::fcs (the controller library).
set_target_properties(evtol_msgs PROPERTIES EXPORT_NAME msgs)
set_target_properties(evtol_fcs PROPERTIES EXPORT_NAME fcs)
set_target_properties(evtol_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(evtol_contract PROPERTIES EXPORT_NAME contract)
set_target_properties(evtol_environment PROPERTIES EXPORT_NAME environment)
set_target_properties(evtol_config PROPERTIES EXPORT_NAME config)
install(TARGETS sim_core evtol_contract evtol_environment evtol_config evtol_msgs evtol_fcs evtol_warnings
        EXPORT evtolTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evtol)
install(DIRECTORY sim_core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evtol/sim_core COMPONENT development
        FILES_MATCHING PATTERN "*.h" PATTERN "apps" EXCLUDE PATTERN "node" EXCLUDE PATTERN "vpm" EXCLUDE)
install(DIRECTORY idl/contract/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evtol/idl/contract COMPONENT development
        FILES_MATCHING PATTERN "*.h")
install(FILES common/config_node.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evtol/common COMPONENT development)
install(DIRECTORY flight_control_stub/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evtol/flight_control_stub
        COMPONENT development FILES_MATCHING PATTERN "*.h" PATTERN "apps" EXCLUDE PATTERN "node" EXCLUDE)
install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/generated/evtol_msgs/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evtol/evtol_msgs
        COMPONENT development FILES_MATCHING PATTERN "*.h")
install(EXPORT evtolTargets NAMESPACE evtol:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evtol
        COMPONENT development)
configure_package_config_file(cmake/evtolConfig.cmake.in ${PROJECT_BINARY_DIR}/evtolConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evtol PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/evtolConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/evtolConfig.cmake ${PROJECT_BINARY_DIR}/evtolConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evtol COMPONENT development)

# The Debian package (cpack -G DEB in the build folder): one package, evtol-hil, whose
# dependencies dpkg-shlibdeps reads off the programs (Debian 12 package names), plus what
# the plots and services run and what find_package(evtol) needs to build against it.
set(CPACK_PACKAGE_NAME evtol-hil)
set(CPACK_PACKAGE_VENDOR "evtol-hil developers")
set(CPACK_PACKAGE_CONTACT "evtol-hil developers <evtol-hil@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "DDS-based hardware-in-the-loop flight simulation of vectored-thrust eVTOL aircraft")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fastdds-tools")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "libeigen3-dev, libyaml-cpp-dev, libspdlog-dev, libfmt-dev, libfastrtps-dev, libfastcdr-dev, cmake, g++")
set(CPACK_GENERATOR DEB)
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build/" "/build-.*/" "/out/" "node_modules/")
include(CPack)
