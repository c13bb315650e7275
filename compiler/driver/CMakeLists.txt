# The driver: the command line and one file per command; the only place that knows every phase.
add_library(weldc_driver
  calibrate.cc
  calibrate_plan.cc
  check.cc
  cli.cc
  compile.cc
  fmt.cc
  import.cc
  import_ocx.cc
  ocx_manifest.cc
  kinematics.cc
  lint.cc
  options.cc
  table2.cc
  sketch.cc
  teach.cc
  urdf.cc
)
target_link_libraries(weldc_driver PUBLIC weldc_build weldc_calibrate weldc_deploy weldc_plan weldc_ocx weldc_lsp weldc_lower weldc_lint weldc_backends weldc_urdf
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(weldc_driver PRIVATE ${DTL_INCLUDE_DIR})
# Where docs/ are published, if they are (SARIF's helpUri and informationUri): none by default.
set(WELDC_DOCS_URL "" CACHE STRING "the URL of weldc's published docs/ folder, for weldc lint's SARIF")
target_compile_definitions(weldc_driver PRIVATE WELDC_VERSION="${PROJECT_VERSION}"
                                               WELDC_DOCS_URL="${WELDC_DOCS_URL}")

add_executable(weldc main.cc)
target_link_libraries(weldc PRIVATE weldc_driver)
if(WELDC_TCMALLOC)
  target_link_libraries(weldc PRIVATE PkgConfig::TCMALLOC)
endif()
set_target_properties(weldc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

weldc_test(driver_test
  calibrate_test.cc
  commands_test.cc
  import_test.cc
  import_ocx_test.cc
  cli_test.cc
  fmt_test.cc
  table2_test.cc
  teach_test.cc
)
target_link_libraries(driver_test PRIVATE weldc_driver weldc_runtime_testdata)
target_compile_definitions(driver_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WELDC_THREE_JS_DIR="${WELDC_THREE_JS_DIR}"
                                              WELDC_VERSION_FOR_TEST="${PROJECT_VERSION}")
