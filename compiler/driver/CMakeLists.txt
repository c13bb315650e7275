# The driver: the command line and one file per command; the only place that knows every phase.
add_library(weldc_driver
  calibrate.cc
  check.cc
  cli.cc
  compile.cc
  import.cc
  kinematics.cc
  options.cc
  output.cc
  readback.cc
  table2.cc
  sketch.cc
  teach.cc
)
target_link_libraries(weldc_driver PUBLIC weldc_lower weldc_backends PRIVATE CLI11::CLI11)

add_executable(weldc main.cc)
target_link_libraries(weldc PRIVATE weldc_driver)
set_target_properties(weldc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

weldc_test(driver_test
  calibrate_test.cc
  commands_test.cc
  import_test.cc
  cli_test.cc
  readback_test.cc
  table2_test.cc
  teach_test.cc
)
target_link_libraries(driver_test PRIVATE weldc_driver weldc_runtime_testdata)
target_compile_definitions(driver_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
