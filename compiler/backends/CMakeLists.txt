# The back-ends: a job in, a controller's files out. They see the job IR and diagnostics only.
add_library(weldc_backends
  backend.cc
  inform.cc
  krl.cc
  rapid.cc
  ref.cc
  ref_reader.cc
  tp.cc
)
target_include_directories(weldc_backends PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_backends PUBLIC weldc_job)

weldc_test(backends_test
  backend_test.cc
  ref_reader_test.cc
)
target_link_libraries(backends_test PRIVATE weldc_backends)
target_compile_definitions(backends_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
