# The back-ends: a job in, a controller's files out. They see the job IR and diagnostics only.
# Every .cc here but the tests is part of the library, so that a new format is its own file
# and its line in backends.def, and nothing else.
file(GLOB backend_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER backend_sources EXCLUDE REGEX "_test\\.cc$")
add_library(weldc_backends ${backend_sources})
target_include_directories(weldc_backends PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_backends PUBLIC weldc_job)

weldc_test(backends_test
  backend_test.cc
  ref_reader_test.cc
)
target_link_libraries(backends_test PRIVATE weldc_backends)
target_compile_definitions(backends_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
