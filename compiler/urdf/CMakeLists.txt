# Robots from and to URDF: `weldc import-urdf`, `weldc export-urdf`. urdfdom reads the files
# (tinyxml2, which it is built on, says where a file is not XML); the export is written here,
# every number exactly (urdfdom's writer keeps six digits).
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml2 console_bridge)

add_library(weldc_urdf
  urdf_export.cc
  urdf_import.cc
)
target_include_directories(weldc_urdf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_urdf PUBLIC weldc_front weldc_runtime PRIVATE PkgConfig::URDFDOM fmt::fmt)

# Against Orocos KDL through kdl_parser (test-only, as in tests/CMakeLists.txt).
find_package(orocos_kdl QUIET)
find_library(WELDC_KDL_PARSER kdl_parser)
find_path(WELDC_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp)
if(orocos_kdl_FOUND AND WELDC_KDL_PARSER AND WELDC_KDL_PARSER_INCLUDE)
  weldc_test(urdf_test urdf_test.cc)
  target_include_directories(urdf_test SYSTEM PRIVATE ${WELDC_KDL_PARSER_INCLUDE} ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(urdf_test PRIVATE weldc_driver weldc_urdf ${WELDC_KDL_PARSER} ${orocos_kdl_LIBRARIES})
  target_compile_definitions(urdf_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  add_test(NAME ImportUrdf COMMAND ${CMAKE_COMMAND} -E echo "no Orocos KDL or kdl_parser: run scripts/install-deps")
  set_tests_properties(ImportUrdf PROPERTIES WILL_FAIL TRUE)
endif()
