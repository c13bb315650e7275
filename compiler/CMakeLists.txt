# The compiler front end, back-ends and driver. For now: the command line and the Table 2
# example, the main job until the block compiler lands.
add_library(weldc_driver table2.cc)
target_include_directories(weldc_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_driver PUBLIC weldc_runtime)

add_executable(weldc main.cc)
target_link_libraries(weldc PRIVATE weldc_driver CLI11::CLI11)
set_target_properties(weldc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

weldc_test(compiler_test table2_test.cc)
target_link_libraries(compiler_test PRIVATE weldc_driver)
