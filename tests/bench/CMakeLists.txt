# Benchmarks: Google Benchmark, Release builds only make sense. The anchors (Orocos KDL)
# are linked here and nowhere else: the product never depends on them.

add_executable(kinematics_bench kinematics_bench.cc)
target_include_directories(kinematics_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinematics_bench PRIVATE weldc_runtime weldc_runtime_testdata benchmark::benchmark ${orocos_kdl_LIBRARIES})

add_executable(front_bench front_bench.cc)
target_link_libraries(front_bench PRIVATE weldc_driver benchmark::benchmark)
target_compile_definitions(front_bench PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(compile_bench compile_bench.cc)
target_link_libraries(compile_bench PRIVATE weldc_driver weldc_plan benchmark::benchmark)
target_compile_definitions(compile_bench PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# weldc deploy to real FTP servers against curl -T (the curl tool): whole runs of the binary.
add_executable(deploy_bench deploy_bench.cc)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(deploy_bench PRIVATE weldc_deploy_test_servers benchmark::benchmark fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(deploy_bench PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WELDC_BINARY="$<TARGET_FILE:weldc>")
add_dependencies(deploy_bench weldc)

# Ceres is the calibration's anchor: linked here only.
add_executable(calibration_bench calibration_bench.cc)
target_link_libraries(calibration_bench PRIVATE weldc_runtime weldc_runtime_testdata benchmark::benchmark Ceres::ceres)

# kdl_parser reading the same URDF is the import's anchor: linked here and in the tests only.
if(orocos_kdl_FOUND AND WELDC_KDL_PARSER AND WELDC_KDL_PARSER_INCLUDE)
  add_executable(urdf_bench urdf_bench.cc)
  target_include_directories(urdf_bench SYSTEM PRIVATE ${WELDC_KDL_PARSER_INCLUDE} ${orocos_kdl_INCLUDE_DIRS})
  target_include_directories(urdf_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(urdf_bench PRIVATE weldc_urdf benchmark::benchmark ${WELDC_KDL_PARSER} ${orocos_kdl_LIBRARIES})
endif()

# libxml2 parsing the same file is the OCX import's anchor.
add_executable(ocx_bench ocx_bench.cc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BENCH_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
target_link_libraries(ocx_bench PRIVATE weldc_ocx weldc_driver benchmark::benchmark PkgConfig::BENCH_LIBXML2)
target_compile_definitions(ocx_bench PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
