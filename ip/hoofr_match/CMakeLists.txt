# The HOOFR matcher IP (seed 000): its algorithm core so far.
add_library(hoofr_match_core STATIC core.cpp)
target_include_directories(hoofr_match_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hoofr_match_core PRIVATE slamvp_warnings)
