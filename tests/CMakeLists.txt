# End-to-end tests of weldc on files: golden diagnostics and hostile inputs.
weldc_test(golden_test golden_test.cc)
target_link_libraries(golden_test PRIVATE weldc_driver)
target_compile_definitions(golden_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

weldc_test(hostile_test hostile_test.cc)
target_link_libraries(hostile_test PRIVATE weldc_driver)
target_compile_definitions(hostile_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
