// Entry point of SystemC test binaries: libsystemc's main() calls sc_main.
#include <gtest/gtest.h>

#include <systemc>

#include "vp/kernel/report.h"

int sc_main(int argc, char* argv[]) {
  ::testing::InitGoogleTest(&argc, argv);
  vp::install_report_handler(/*quiet=*/true, /*verbose=*/false);
  return RUN_ALL_TESTS();
}
