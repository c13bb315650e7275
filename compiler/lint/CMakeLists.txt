# The lint: rules over standard programs (docs/lint.md), their allows, the welding data.
add_library(weldc_lint
  allow.cc
  lint.cc
  program_rules.cc
  range.cc
  welding_data.cc
)
target_link_libraries(weldc_lint PUBLIC weldc_lower weldc_sema)
