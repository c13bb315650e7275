# The front end: source files, diagnostics, the units of the language, the parse into the
# typed AST (PEGTL stops here), CSV manifests, the workspace that reads files and imports, and
# the thread pool every phase shares.
add_library(weldc_front
  csv.cc
  csv_manifest.cc
  diagnostics.cc
  file_reader.cc
  format.cc
  json_text.cc
  xml_text.cc
  numbers.cc
  parallel.cc
  parse.cc
  sarif.cc
  source.cc
  units.cc
  workspace.cc
)
target_include_directories(weldc_front PUBLIC ${PROJECT_SOURCE_DIR})
# The standard library weldc is built with; $WELDC_STDLIB overrides it at run time.
target_compile_definitions(weldc_front PRIVATE WELDC_STDLIB_DIR="${PROJECT_SOURCE_DIR}/stdlib")
target_link_libraries(weldc_front PUBLIC weldc_grammar fmt::fmt nlohmann_json::nlohmann_json)

weldc_test(front_test
  diagnostics_test.cc
  format_test.cc
  json_read_test.cc
  json_text_test.cc
  numbers_test.cc
  workspace_test.cc
  parse_test.cc
  units_test.cc
)
target_link_libraries(front_test PRIVATE weldc_front weldc_runtime)
target_compile_definitions(front_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A CSV manifest goes through every check of `weldc check`: its test runs the command.
weldc_test(csv_manifest_test csv_manifest_test.cc)
target_link_libraries(csv_manifest_test PRIVATE weldc_driver)
target_compile_definitions(csv_manifest_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
