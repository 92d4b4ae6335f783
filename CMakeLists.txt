cmake_minimum_required(VERSION 3.25)
project(evtol_hil VERSION 0.4.0 LANGUAGES CXX)

# Release unless the user asks otherwise: what a user builds with `cmake -S . -B build` is
# what CI tests. (RelWithDebInfo gives callgrind annotations: tools/bench.)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Unity batches: each target's sources compile eight to a translation unit, so the heavy
# headers (Eigen, Fast DDS, gtest, yaml-cpp) are parsed once per batch, not once per file;
# a fresh build takes about half the time (docs/testing.md). Off: every file on its own, as
# tools/build_types.sh also builds, so a file that leans on its batch's includes shows.
option(EVTOL_UNITY_BUILD "Compile each target's sources in batches of eight" ON)
set(CMAKE_UNITY_BUILD ${EVTOL_UNITY_BUILD})
# -DCMAKE_UNITY_BUILD_BATCH_SIZE=0 puts each target's files in one unit: a name two files of
# a target define alike then fails at once, wherever the batches' boundaries fall.
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8 CACHE STRING "Sources per unity translation unit (0: a target's all)")

# Warnings are errors for developers and CI (the CI environment variable, set by .ci/run and
# by most CI services, or -DEVTOL_WERROR=ON), never in a user's build: a new compiler's
# false positive must not stop someone building a release.
if(DEFINED ENV{CI})
  set(evtol_werror_default ON)
else()
  set(evtol_werror_default OFF)
endif()
option(EVTOL_WERROR "Treat warnings in project code as errors" ${evtol_werror_default})

# A sanitizer build (tools/soak/soak.sh asan): -DEVTOL_SANITIZE=address (or address,undefined)
# instruments every target of the project; tests then run under it.
set(EVTOL_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address or address,undefined (empty: none)")
if(EVTOL_SANITIZE)
  add_compile_options(-fsanitize=${EVTOL_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${EVTOL_SANITIZE})
endif()

# Warnings apply to our targets only (through this interface library), never to
# third-party headers, which are included as system headers.
add_library(evtol_warnings INTERFACE)
target_compile_options(evtol_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
  $<$<BOOL:${EVTOL_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(sim_core)
add_subdirectory(flight_control_stub)
add_subdirectory(campaign)
add_subdirectory(io_adapters)
add_subdirectory(tests)

include(cmake/install.cmake)
