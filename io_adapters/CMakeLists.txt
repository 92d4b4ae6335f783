# The wire side of HIL: protocol codecs as libraries (no DDS, tested on their own);
# the adapter processes arrive with the IO-adapter issue.
add_library(evtol_mavlink mavlink/message.cpp mavlink/frame.cpp)
target_include_directories(evtol_mavlink PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evtol_mavlink PRIVATE evtol_warnings)
