# The compiler: front end (source, diagnostics, parse, units, check), and the driver.
find_package(nlohmann_json 3 REQUIRED)

add_library(weldc_front
  check.cc
  csv.cc
  csv_manifest.cc
  diagnostics.cc
  eval.cc
  job.cc
  lower.cc
  parse.cc
  robots.cc
  source.cc
  units.cc
  workspace.cc
)
target_include_directories(weldc_front PUBLIC ${PROJECT_SOURCE_DIR})
# The standard library weldc is built with; $WELDC_STDLIB overrides it at run time.
target_compile_definitions(weldc_front PRIVATE WELDC_STDLIB_DIR="${PROJECT_SOURCE_DIR}/stdlib")
target_link_libraries(weldc_front PUBLIC weldc_runtime weldc_grammar fmt::fmt nlohmann_json::nlohmann_json)

add_library(weldc_driver
  backend.cc
  backend_inform.cc
  backend_krl.cc
  backend_rapid.cc
  backend_ref.cc
  backend_tp.cc
  calibrate.cc
  commands.cc
  compile.cc
  import.cc
  output.cc
  ref_reader.cc
  section_job.cc
  table2.cc
)
target_include_directories(weldc_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_driver PUBLIC weldc_front)

add_executable(weldc main.cc)
target_link_libraries(weldc PRIVATE weldc_driver CLI11::CLI11)
set_target_properties(weldc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

weldc_test(compiler_test
  backend_test.cc
  calibrate_test.cc
  commands_test.cc
  csv_manifest_test.cc
  diagnostics_test.cc
  import_test.cc
  parse_test.cc
  ref_reader_test.cc
  robots_test.cc
  table2_test.cc
  units_test.cc
)
target_link_libraries(compiler_test PRIVATE weldc_driver)
target_compile_definitions(compiler_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
