# The driver: the command line and one file per command; the only place that knows every phase.
add_library(weldc_driver
  build_cache.cc
  calibrate.cc
  check.cc
  cli.cc
  compile.cc
  fmt.cc
  import.cc
  json_text.cc
  kinematics.cc
  lint.cc
  lsp.cc
  lsp_names.cc
  options.cc
  output.cc
  readback.cc
  sarif.cc
  table2.cc
  sketch.cc
  teach.cc
  view.cc
  ${CMAKE_CURRENT_BINARY_DIR}/view_page.cc
)
target_link_libraries(weldc_driver PUBLIC weldc_lower weldc_lint weldc_backends PRIVATE CLI11::CLI11 weldc_xxhash)
target_include_directories(weldc_driver PRIVATE ${DTL_INCLUDE_DIR})
target_compile_definitions(weldc_driver PRIVATE WELDC_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs" WELDC_VERSION="${PROJECT_VERSION}")

# weldc view's page is written for three.js r111, Debian 12's libjs-three: weldc copies it
# beside every page it writes, so the page opens with no network.
find_file(WELDC_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED
          DOC "three.js r111 (Debian package libjs-three)")
file(STRINGS ${WELDC_THREE_JS} three_revision REGEX "REVISION=\"111\"" LIMIT_COUNT 1)
if(NOT three_revision)
  message(FATAL_ERROR "${WELDC_THREE_JS} is not three.js r111 (the page of weldc view is written for it)")
endif()
get_filename_component(three_dir ${WELDC_THREE_JS} DIRECTORY)
target_compile_definitions(weldc_driver PRIVATE WELDC_THREE_JS_DIR="${three_dir}")
file(READ view/page.html WELDC_VIEW_PAGE)
configure_file(view/page.cc.in ${CMAKE_CURRENT_BINARY_DIR}/view_page.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS view/page.html)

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
  json_text_test.cc
  cli_test.cc
  fmt_test.cc
  lsp_test.cc
  output_test.cc
  readback_test.cc
  table2_test.cc
  teach_test.cc
)
target_link_libraries(driver_test PRIVATE weldc_driver weldc_runtime_testdata)
target_compile_definitions(driver_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WELDC_THREE_JS_DIR="${three_dir}"
                                              WELDC_VERSION_FOR_TEST="${PROJECT_VERSION}")
