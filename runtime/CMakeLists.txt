# The kinematics runtime: a library the compiler links and a user could embed. It depends
# on Eigen and fmt only, and never on compiler/.
add_library(weldc_runtime
  frame.cc
  calibration.cc
  ik.cc
  kinematics.cc
  robot_model.cc
)
target_include_directories(weldc_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_runtime PUBLIC Eigen3::Eigen fmt::fmt)

# The paper's robots built in code, as test data for the runtime's tests and the
# benchmarks: the product loads them from stdlib/robots/ instead.
add_library(weldc_runtime_testdata testdata/paper_robots.cc)
target_link_libraries(weldc_runtime_testdata PUBLIC weldc_runtime)

weldc_test(runtime_test
  calibration_test.cc
  frame_test.cc
  ik_test.cc
  kinematics_test.cc
)
target_link_libraries(runtime_test PRIVATE weldc_runtime weldc_runtime_testdata)
