# The compiler, a library per phase. Data moves one way, and so do the dependencies
# (docs/architecture.md; scripts/check-deps holds them to it):
#   front -> sema -> lower -> backends, lower -> lint, and the driver on top of them all.
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(front)
add_subdirectory(sema)
add_subdirectory(lower)
add_subdirectory(lint)
add_subdirectory(backends)
add_subdirectory(build)
add_subdirectory(lsp)
add_subdirectory(calibrate)
add_subdirectory(urdf)
add_subdirectory(deploy)
add_subdirectory(plan)
add_subdirectory(ocx)
add_subdirectory(driver)
