# The block build: a manifest's blocks planned, their sections compiled in parallel into jobs
# and files, the block's own files emitted, its folder committed, the block list remembered
# (docs/architecture.md). weldc compile, simulate and view are this library's.
add_library(weldc_build
  build.cc
  build_cache.cc
  commit.cc
  compile.cc
  disk.cc
  emit.cc
  folder_swap.cc
  names.cc
  plan.cc
  plan_chart.cc
  readback.cc
  remember.cc
  resources.cc
  seal.cc
  view.cc
  ${CMAKE_CURRENT_BINARY_DIR}/view_page.cc
)
target_link_libraries(weldc_build PUBLIC weldc_lower weldc_backends PRIVATE weldc_sema weldc_urdf nlohmann_json::nlohmann_json weldc_xxhash)

# weldc view's page is written for three.js r111, Debian 12's libjs-three: weldc copies it
# beside every page it writes, so the page opens with no network.
find_file(WELDC_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED
          DOC "three.js r111 (Debian package libjs-three)")
file(STRINGS ${WELDC_THREE_JS} three_revision REGEX "REVISION=\"111\"" LIMIT_COUNT 1)
if(NOT three_revision)
  message(FATAL_ERROR "${WELDC_THREE_JS} is not three.js r111 (the page of weldc view is written for it)")
endif()
get_filename_component(WELDC_THREE_JS_DIR ${WELDC_THREE_JS} DIRECTORY)
set(WELDC_THREE_JS_DIR ${WELDC_THREE_JS_DIR} PARENT_SCOPE)
target_compile_definitions(weldc_build PRIVATE WELDC_THREE_JS_DIR="${WELDC_THREE_JS_DIR}")
file(READ view/page.html WELDC_VIEW_PAGE)
configure_file(view/page.cc.in ${CMAKE_CURRENT_BINARY_DIR}/view_page.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS view/page.html)

weldc_test(build_test
  names_test.cc
  folder_swap_test.cc
  readback_test.cc
  seal_test.cc
)
target_link_libraries(build_test PRIVATE weldc_build weldc_runtime_testdata nlohmann_json::nlohmann_json)
