# The grammar is header-only PEGTL; its test checks the grammar itself.
find_package(pegtl 3.2.7 REQUIRED)
add_library(weldc_grammar INTERFACE)
target_include_directories(weldc_grammar INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(weldc_grammar INTERFACE taocpp::pegtl)

weldc_test(grammar_test grammar_test.cc)
target_link_libraries(grammar_test PRIVATE weldc_grammar)
