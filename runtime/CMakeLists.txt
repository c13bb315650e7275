# The kinematics runtime: a library the compiler links and a user could embed. It depends
# on Eigen, fmt and FCL (distances, behind runtime/geometry.h) only, and never on compiler/.
add_library(weldc_runtime
  calibration.cc
  clearance.cc
  eigenvalues.cc
  frame.cc
  geometry.cc
  ideal_arm.cc
  ik.cc
  kinematics.cc
  margins.cc
  placement.cc
  robot_model.cc
  simulator.cc
)
# Its headers are in include/weldc/runtime/ and included as "weldc/runtime/ik.h" (the installed
# package's form, as fmt's and Eigen's are); its private ones stay here, beside its sources.
target_include_directories(weldc_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                 $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(weldc_runtime PUBLIC Eigen3::Eigen fmt::fmt PRIVATE fcl)
if(WELDC_SANITIZE OR WELDC_FUZZ)
  # Eigen's numerics lean on inlining: instrumented at -O1 (the rest of that build's level), the
  # calibration tests ran 17 times slower than released (197 s against 11.7 s for one). The
  # runtime alone is built at -O2 there. And UndefinedBehaviorSanitizer's checks of every
  # pointer's alignment, nullness and object size kept Eigen's expression templates from being
  # inlined at all: with them a calibration test ran 35 times slower than released, without them
  # about 7 (11.2 s, 1.8 s and 0.25 s at -O1). Without those three, `pointer-overflow` (every
  # address computed, checked for wrapping around the address space) was the next: 42.7 s with it
  # and 13.7 s without for the longest calibration test. AddressSanitizer checks those same
  # accesses against their objects, and every other check of UndefinedBehaviorSanitizer
  # (overflow of integers, shifts, conversions, bounds, enums) stays on.
  target_compile_options(weldc_runtime PRIVATE -O2 -fno-sanitize=alignment,null,object-size,pointer-overflow)
endif()
if(WELDC_FUZZ)
  # The fuzzer is after the language, not the kinematics: the runtime gets no coverage
  # instrumentation, which cost the Eigen loops of the calibration tests most of their time.
  target_compile_options(weldc_runtime PRIVATE -fno-sanitize=fuzzer-no-link)
endif()

# Installed as a CMake package: an outside project does find_package(weldc) and links
# weldc::runtime, and includes <weldc/runtime/ik.h>.
set_target_properties(weldc_runtime PROPERTIES EXPORT_NAME runtime)
install(TARGETS weldc_runtime EXPORT weldcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/weldc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT weldcTargets NAMESPACE weldc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/weldc)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/weldcConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/weldcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/weldc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/weldcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/weldcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/weldcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/weldc)

# The paper's robots built in code, as test data for the runtime's tests and the
# benchmarks: the product loads them from stdlib/robots/ instead.
add_library(weldc_runtime_testdata testdata/paper_robots.cc)
target_link_libraries(weldc_runtime_testdata PUBLIC weldc_runtime)

weldc_test(runtime_test
  calibration_test.cc
  clearance_test.cc
  eigenvalues_test.cc
  frame_test.cc
  geometry_test.cc
  ideal_arm_test.cc
  ik_test.cc
  kinematics_test.cc
  margins_test.cc
  placement_test.cc
  simulator_test.cc
)
target_link_libraries(runtime_test PRIVATE weldc_runtime weldc_runtime_testdata)
