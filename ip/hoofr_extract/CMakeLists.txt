# The HOOFR extractor IP (seed 000).
add_library(hoofr_extract_core STATIC core.cpp)
target_include_directories(hoofr_extract_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hoofr_extract_core PUBLIC fast_brief_core PRIVATE slamvp_warnings)
target_sources(slamvp_scenario PRIVATE config.cpp)
target_sources(slamvp_core PRIVATE model.cpp)
target_link_libraries(slamvp_core PUBLIC hoofr_extract_core)
target_link_libraries(slamvp_scenario PUBLIC hoofr_extract_core)
