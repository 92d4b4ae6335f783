# Run by `cmake --install` (cmake/install.cmake): writes the bench services with the
# checkout's placeholders replaced by the installed paths, then installs them (DESTDIR and
# the package's staging folder respected by file(INSTALL)). The units read the installed
# evtol.env first, then /etc/evtol/evtol.env when it exists (a host's own settings).
set(prefix "${CMAKE_INSTALL_PREFIX}")
set(data "${prefix}/${EVTOL_DATA}")
set(bin "${prefix}/${EVTOL_BINDIR}")
set(unit_dir "${prefix}/lib/systemd/system")
# A staging folder per destination: two installs of one build (a prefix, CPack) never share it.
string(MD5 stage_key "$ENV{DESTDIR}${prefix}")
set(EVTOL_UNIT_STAGE "${EVTOL_UNIT_STAGE}/${stage_key}")
file(REMOVE_RECURSE "${EVTOL_UNIT_STAGE}")
file(MAKE_DIRECTORY "${EVTOL_UNIT_STAGE}")
file(GLOB units "${EVTOL_UNIT_SOURCE}/*.service" "${EVTOL_UNIT_SOURCE}/*.target" "${EVTOL_UNIT_SOURCE}/evtol.env")
foreach(unit IN LISTS units)
  file(READ "${unit}" text)
  # @EVTOL_BUILD@/<folder>/<program>: every program is in bin/ once installed.
  string(REGEX REPLACE "@EVTOL_BUILD@/[A-Za-z_]+/" "${bin}/" text "${text}")
  string(REPLACE "@EVTOL_ROOT@" "${data}" text "${text}")
  string(REPLACE "EnvironmentFile=/etc/evtol/evtol.env"
                 "EnvironmentFile=${unit_dir}/evtol.env\nEnvironmentFile=-/etc/evtol/evtol.env" text "${text}")
  if(text MATCHES "@EVTOL_[A-Z]+@")
    message(FATAL_ERROR "${unit}: a placeholder the installer does not know: ${CMAKE_MATCH_0}")
  endif()
  get_filename_component(name "${unit}" NAME)
  file(WRITE "${EVTOL_UNIT_STAGE}/${name}" "${text}")
endforeach()
file(GLOB staged "${EVTOL_UNIT_STAGE}/*")
file(INSTALL ${staged} DESTINATION "${unit_dir}")
