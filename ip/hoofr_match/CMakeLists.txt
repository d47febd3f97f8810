# The HOOFR matcher IP (seed 000).
add_library(hoofr_match_core STATIC core.cpp)
target_include_directories(hoofr_match_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hoofr_match_core PRIVATE slamvp_warnings)
target_sources(slamvp_scenario PRIVATE config.cpp)
target_sources(slamvp_core PRIVATE model.cpp)
target_link_libraries(slamvp_core PUBLIC hoofr_match_core)
