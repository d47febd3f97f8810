# The FAST + BRIEF extractor IP.
add_library(fast_brief_core STATIC core.cpp stream_extractor.cpp line_buffers.cpp)
target_include_directories(fast_brief_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fast_brief_core PRIVATE slamvp_warnings)
target_sources(slamvp_scenario PRIVATE config.cpp)
target_sources(slamvp_core PRIVATE model.cpp)
target_link_libraries(slamvp_core PUBLIC fast_brief_core)
