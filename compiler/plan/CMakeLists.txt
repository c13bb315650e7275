# weldc plan: which robot system welds which section of a block, in what order, and the block's
# finish time; each section compiled (simulated) on each candidate system.
add_library(weldc_plan feasibility.cc plan.cc schedule.cc)
target_link_libraries(weldc_plan PUBLIC weldc_build PRIVATE nlohmann_json::nlohmann_json fmt::fmt)

weldc_test(plan_test schedule_test.cc plan_test.cc)
target_link_libraries(plan_test PRIVATE weldc_plan nlohmann_json::nlohmann_json)
target_compile_definitions(plan_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
