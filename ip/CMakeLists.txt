# The vision IPs' algorithm cores: plain C++, no SystemC (models link them; so do tests and tools).
add_library(fast_brief_core STATIC fast_brief/core.cpp fast_brief/stream_extractor.cpp fast_brief/line_buffers.cpp)
target_include_directories(fast_brief_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fast_brief_core PRIVATE slamvp_warnings)

add_library(correlator_core STATIC correlator/core.cpp correlator/stream_correlator.cpp)
target_include_directories(correlator_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(correlator_core PUBLIC fast_brief_core PRIVATE slamvp_warnings)
