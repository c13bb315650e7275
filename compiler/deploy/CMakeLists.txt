# weldc deploy: a compiled block's jobs handed to each robot system's controller (FTP, FTPS,
# SFTP through libcurl, or a mounted folder), each file verified where it lands.
find_package(CURL REQUIRED)
add_library(weldc_deploy deploy.cc netrc.cc transfer.cc)
target_link_libraries(weldc_deploy PUBLIC weldc_build PRIVATE CURL::libcurl nlohmann_json::nlohmann_json fmt::fmt)

# Test-only: real servers on localhost for the tests and the benchmark (Debian's python, whose
# python3-pyftpdlib they run).
add_library(weldc_deploy_test_servers test_servers.cc)
target_compile_definitions(weldc_deploy_test_servers PRIVATE WELDC_SYSTEM_PYTHON="/usr/bin/python3")
target_include_directories(weldc_deploy_test_servers PUBLIC ${PROJECT_SOURCE_DIR})

weldc_test(deploy_test deploy_test.cc)
target_link_libraries(deploy_test PRIVATE weldc_deploy weldc_deploy_test_servers nlohmann_json::nlohmann_json)
target_compile_definitions(deploy_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
