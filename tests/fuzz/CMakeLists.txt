# The libFuzzer target, with clang only (WELDC_FUZZ=ON; see tests/fuzz/run).
add_executable(check_fuzz check_fuzz.cc)
target_compile_options(check_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(check_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(check_fuzz PRIVATE weldc_driver)
