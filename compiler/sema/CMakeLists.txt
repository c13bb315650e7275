# Meaning: evaluation with dimensional analysis, the checks of every kind of declaration,
# and robot models and systems into the runtime's RobotModel.
add_library(weldc_sema
  check.cc
  check_block.cc
  cells.cc
  check_program.cc
  eval.cc
  field_set.cc
  functions.cc
  robots.cc
  scope.cc
)
target_link_libraries(weldc_sema PUBLIC weldc_front weldc_runtime)

weldc_test(sema_test check_helpers_test.cc eval_test.cc robots_test.cc)
target_link_libraries(sema_test PRIVATE weldc_sema weldc_runtime_testdata)
target_compile_definitions(sema_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
