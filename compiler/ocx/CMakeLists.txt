# weldc import-ocx: the plates, stiffeners and seams of a ship's 3D model in OCX (Open Class 3D
# Exchange), read with libxml2 (Debian's libxml2-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
add_library(weldc_ocx curves.cc read.cc seams.cc sections.cc)
target_link_libraries(weldc_ocx PUBLIC weldc_front Eigen3::Eigen PRIVATE PkgConfig::LIBXML2 fmt::fmt)

weldc_test(ocx_test curves_test.cc read_test.cc seams_test.cc)
target_link_libraries(ocx_test PRIVATE weldc_ocx fmt::fmt)
target_compile_definitions(ocx_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
