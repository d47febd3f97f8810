# The example IP: built into its own test binary with the generic
# register-table test, registered by SLAMVP_REGISTER_COMPONENT (model.cpp),
# so the platform and every scenario outside this binary never see it.
slamvp_test_binary(slamvp_example_ip_tests example_ip
  ${PROJECT_SOURCE_DIR}/tests/support/sc_main.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
  ${PROJECT_SOURCE_DIR}/tests/unit/test_register_tables.cpp
  config.cpp
  model.cpp
  test_line_stats.cpp
)
target_link_libraries(slamvp_example_ip_tests PRIVATE slamvp_core GTest::gtest ${OpenCV_LIBS}
                                                      slamvp_warnings)
