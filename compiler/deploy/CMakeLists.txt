# weldc deploy: a compiled block's jobs handed to each robot system's controller (FTP, FTPS,
# SFTP through libcurl, or a mounted folder), each file verified where it lands.
find_package(CURL REQUIRED)
add_library(weldc_deploy deploy.cc netrc.cc transfer.cc)
target_link_libraries(weldc_deploy PUBLIC weldc_build PRIVATE CURL::libcurl nlohmann_json::nlohmann_json fmt::fmt)

weldc_test(deploy_test deploy_test.cc)
target_link_libraries(deploy_test PRIVATE weldc_deploy nlohmann_json::nlohmann_json)
target_compile_definitions(deploy_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WELDC_SYSTEM_PYTHON="/usr/bin/python3")
