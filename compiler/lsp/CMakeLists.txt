# The language server (weldc lsp): JSON-RPC over stdio, open documents in front of the file
# system, and what each name of a file refers to. The driver only starts it.
add_library(weldc_lsp
  annotations.cc
  fixes.cc
  lsp.cc
  names.cc
  rename.cc
  text_ranges.cc
)
target_link_libraries(weldc_lsp PUBLIC weldc_front PRIVATE weldc_lint weldc_sema nlohmann_json::nlohmann_json fmt::fmt)
# The server names itself and its version to the editor (initialize's serverInfo).
target_compile_definitions(weldc_lsp PRIVATE WELDC_VERSION="${PROJECT_VERSION}")

weldc_test(lsp_test lsp_test.cc text_ranges_test.cc)
target_link_libraries(lsp_test PRIVATE weldc_lsp nlohmann_json::nlohmann_json)
target_compile_definitions(lsp_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
