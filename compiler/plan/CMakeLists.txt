# weldc plan: which robot system welds which section of a block, in what order, and the block's
# finish time; each section compiled (simulated) on each candidate system.
# CBC (Debian's coinor-libcbc-dev) proves the lower bound.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
add_library(weldc_plan bound.cc feasibility.cc plan.cc schedule.cc)
target_link_libraries(weldc_plan PUBLIC weldc_build PRIVATE PkgConfig::CBC nlohmann_json::nlohmann_json fmt::fmt)

weldc_test(plan_test bound_test.cc schedule_test.cc plan_test.cc random_blocks_test.cc)
target_link_libraries(plan_test PRIVATE weldc_plan nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(plan_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
