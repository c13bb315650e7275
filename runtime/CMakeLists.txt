# The kinematics runtime: a library the compiler links and a user could embed. It depends
# on Eigen and fmt only, and never on compiler/.
add_library(weldc_runtime
  frame.cc
  calibration.cc
  ik.cc
  kinematics.cc
  paper_robots.cc
  robot_model.cc
)
target_include_directories(weldc_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_runtime PUBLIC Eigen3::Eigen fmt::fmt)

weldc_test(runtime_test
  calibration_test.cc
  frame_test.cc
  ik_test.cc
  kinematics_test.cc
)
target_link_libraries(runtime_test PRIVATE weldc_runtime)
