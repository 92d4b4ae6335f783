# A project outside the tree that builds against an installed evtol (cmake --install ...
# --prefix P, then -DCMAKE_PREFIX_PATH=P): tests/integration/install_test.sh builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(evtol_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(evtol 0.4 REQUIRED)
add_executable(evtol_consumer main.cpp)
target_link_libraries(evtol_consumer PRIVATE evtol::sim_core evtol::msgs evtol::fcs)
target_compile_definitions(evtol_consumer PRIVATE EVTOL_DATA="${evtol_DATA_DIR}")
