# The BRIEF correlator IP (its core shares the FAST + BRIEF line buffers and pattern).
add_library(correlator_core STATIC core.cpp stream_correlator.cpp)
target_include_directories(correlator_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(correlator_core PUBLIC fast_brief_core PRIVATE slamvp_warnings)
target_sources(slamvp_scenario PRIVATE config.cpp)
target_sources(slamvp_core PRIVATE model.cpp)
target_link_libraries(slamvp_core PUBLIC correlator_core)
