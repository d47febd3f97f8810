# The HOOFR extractor IP (seed 000): its algorithm core so far.
add_library(hoofr_extract_core STATIC core.cpp)
target_include_directories(hoofr_extract_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hoofr_extract_core PUBLIC fast_brief_core PRIVATE slamvp_warnings)
