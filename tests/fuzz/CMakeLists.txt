# The libFuzzer targets, with clang only (WELDC_FUZZ=ON; see tests/fuzz/run): the checker and
# compiler on any file, the language server on any input stream, the output folder's lists.
foreach(target check_fuzz lsp_fuzz lists_fuzz)
  add_executable(${target} ${target}.cc)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
target_link_libraries(check_fuzz PRIVATE weldc_driver)
target_link_libraries(lsp_fuzz PRIVATE weldc_lsp)
target_compile_definitions(lsp_fuzz PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(lists_fuzz PRIVATE weldc_build)
