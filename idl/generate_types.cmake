# Generates the C++ of one IDL file with fastddsgen, deterministically, and checks it.
#
#   cmake -DFASTDDSGEN=... -DIDL=dir/name.idl -DINCLUDE_DIR=dir -DOUT_DIR=dir -DSCRATCH=dir
#         -P generate_types.cmake
#
# Why one call per file, each with a scratch folder of its own (idl/README.md, "Generation"):
# fastddsgen 2.3 runs the C preprocessor into <temp dir>/<name>.cc, with /tmp/ as the temp
# dir unless -t names another, and parses that file back. Two fastddsgen runs at once (two
# builds, a build and the generation test) write and read the very same /tmp/common.cc, and
# one of them parses a file the other is still writing: a common.h with no types. Each
# call also re-generates every file its IDL includes, into the output folder (common.idl
# six times in one call given all six files). Here each call preprocesses into SCRATCH/tmp
# and writes into SCRATCH/out; only name.h, name.cxx, namePubSubTypes.h and
# namePubSubTypes.cxx are moved into OUT_DIR, and only when their bytes changed.
cmake_minimum_required(VERSION 3.25)
foreach(var FASTDDSGEN IDL INCLUDE_DIR OUT_DIR SCRATCH)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "generate_types.cmake: -D${var}=... is required")
  endif()
endforeach()

get_filename_component(name "${IDL}" NAME_WE)
file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}/tmp" "${SCRATCH}/out" "${OUT_DIR}")

execute_process(
  COMMAND "${FASTDDSGEN}" -replace -t "${SCRATCH}/tmp" -d "${SCRATCH}/out" -I "${INCLUDE_DIR}" "${IDL}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# fastddsgen 2.3 exits 0 on some parse errors: its ERROR lines are the verdict too.
if(NOT rc EQUAL 0 OR out MATCHES "ERROR" OR err MATCHES "ERROR")
  message(FATAL_ERROR "fastddsgen failed on ${IDL} (exit ${rc}):\n${out}\n${err}")
endif()

# Every type the IDL declares must be in the generated header (and every struct in the
# PubSubTypes header): a partial generation fails here, naming the file and the type.
file(READ "${IDL}" idl_text)
string(REGEX REPLACE "//[^\n]*" "" idl_text "${idl_text}")
string(REGEX MATCHALL "(struct|enum)[ \t\r\n]+[A-Za-z_][A-Za-z0-9_]*" decls "${idl_text}")
if(NOT decls)
  message(FATAL_ERROR "${IDL}: declares no struct or enum (nothing to generate)")
endif()
set(header "${SCRATCH}/out/${name}.h")
set(pubsub_header "${SCRATCH}/out/${name}PubSubTypes.h")
foreach(file IN ITEMS "${header}" "${SCRATCH}/out/${name}.cxx" "${pubsub_header}" "${SCRATCH}/out/${name}PubSubTypes.cxx")
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "fastddsgen wrote no ${file} for ${IDL}:\n${out}")
  endif()
endforeach()
file(READ "${header}" header_text)
file(READ "${pubsub_header}" pubsub_text)
foreach(decl IN LISTS decls)
  string(REGEX REPLACE "^(struct|enum)[ \t\r\n]+" "" type "${decl}")
  if(decl MATCHES "^struct")
    if(NOT header_text MATCHES "class ${type}[ \t\r\n]")
      message(FATAL_ERROR "${header}: no class ${type}, which ${IDL} declares (partial generation)")
    endif()
    if(NOT pubsub_text MATCHES "class ${type}PubSubType[ \t\r\n]")
      message(FATAL_ERROR "${pubsub_header}: no class ${type}PubSubType, which ${IDL} declares (partial generation)")
    endif()
  elseif(NOT header_text MATCHES "enum ${type}[ \t\r\n:]")
    message(FATAL_ERROR "${header}: no enum ${type}, which ${IDL} declares (partial generation)")
  endif()
endforeach()

# fastddsgen 2.3's constructor template writes a Java object's identity hash into a comment
# per member ("// m_frame com.eprosima.idl.parser.typecode.PrimitiveTypeCode@2f490758"),
# different on every run: dropped, so the same IDL always gives the same bytes.
foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
  set(file "${SCRATCH}/out/${name}${suffix}")
  file(READ "${file}" text)
  string(REGEX REPLACE "(// [A-Za-z0-9_]+ com\\.eprosima\\.[A-Za-z0-9_.]+)@[0-9a-f]+" "\\1" stable "${text}")
  if(NOT stable STREQUAL text)
    file(WRITE "${file}" "${stable}")
  endif()
  file(COPY_FILE "${file}" "${OUT_DIR}/${name}${suffix}" ONLY_IF_DIFFERENT)
endforeach()
file(REMOVE_RECURSE "${SCRATCH}")
