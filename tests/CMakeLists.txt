# End-to-end tests of weldc on files: golden diagnostics and hostile inputs.
weldc_test(golden_test golden_test.cc)
target_link_libraries(golden_test PRIVATE weldc_driver fmt::fmt)
target_compile_definitions(golden_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

weldc_test(hostile_test hostile_test.cc)
target_link_libraries(hostile_test PRIVATE weldc_driver)
target_compile_definitions(hostile_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

weldc_test(compile_test compile_test.cc)
target_link_libraries(compile_test PRIVATE weldc_driver)
target_compile_definitions(compile_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The stdlib's standard programs hold the joints weldc teach gives them now.
add_test(NAME TeachStdlib COMMAND ${CMAKE_COMMAND} -E env WELDC=$<TARGET_FILE:weldc>
         bash ${PROJECT_SOURCE_DIR}/scripts/teach-stdlib --check)

# The standard library and the examples are kept in weldc fmt's layout.
add_test(NAME FmtStdlibAndExamples COMMAND $<TARGET_FILE:weldc> fmt --check stdlib examples
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Every standard program compiles, path simulated, at every corner of its section type's
# ranges (where the requirements hold) on cart01.
add_test(NAME StdlibRangesOnCart01 COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/stdlib/ranges_check.py $<TARGET_FILE:weldc>)

# docs/authoring.md, run as written: its commands' output as the page shows it, and the
# section type it writes the standard library's.
add_test(NAME AuthoringWalkthrough COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/docs/walkthrough_check.py $<TARGET_FILE:weldc>)

# The section types' drawings in docs/sections are what weldc sketch draws now.
add_test(NAME SketchStdlib COMMAND ${CMAKE_COMMAND} -E env WELDC=$<TARGET_FILE:weldc>
         bash ${PROJECT_SOURCE_DIR}/scripts/sketch-stdlib --check)

# The page of weldc view in a real browser (headless Chromium): the example block's page
# loads with no error, its robot's forward kinematics agree with the simulated path, and it
# draws something; once on the first section, once on a refused one, once on a robot drawn by
# its meshes.
add_test(NAME ViewInBrowser COMMAND bash ${PROJECT_SOURCE_DIR}/tests/view/run $<TARGET_FILE:weldc>
         ${CMAKE_CURRENT_BINARY_DIR}/view)
set_tests_properties(ViewInBrowser PROPERTIES TIMEOUT 300)

# weldc lint's SARIF, validated by Microsoft's SARIF validator (scripts/install-deps puts it
# in /usr/local/lib/weldc-test-tools); the stdlib lints clean.
# Called as the executable itself, not through npm's node wrapper (bin.js), which a code host's
# runner would not have either.
find_program(WELDC_SARIF_MULTITOOL_EXE Sarif.Multitool
             PATHS /usr/local/lib/weldc-test-tools/node_modules/@microsoft/sarif-multitool-linux
             NO_DEFAULT_PATH DOC "Microsoft's SARIF validator (npm @microsoft/sarif-multitool)")
if(WELDC_SARIF_MULTITOOL_EXE)
  add_test(NAME LintSarif COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/lint/sarif_check.py $<TARGET_FILE:weldc>
           ${WELDC_SARIF_MULTITOOL_EXE})
  set_tests_properties(LintSarif PROPERTIES TIMEOUT 600)
else()
  add_test(NAME LintSarif COMMAND ${CMAKE_COMMAND} -E echo
           "no Sarif.Multitool in /usr/local/lib/weldc-test-tools: run scripts/install-deps")
  set_tests_properties(LintSarif PROPERTIES WILL_FAIL TRUE)
endif()

# grammar/weld.tmLanguage.json through VS Code's TextMate tokenizer (npm vscode-textmate and
# vscode-oniguruma, which scripts/install-deps puts in /usr/local/lib/weldc-test-tools).
set(WELDC_TEST_NODE_MODULES /usr/local/lib/weldc-test-tools/node_modules)
find_program(WELDC_NODE node DOC "Node.js, for the TextMate grammar's test")
if(WELDC_NODE AND EXISTS ${WELDC_TEST_NODE_MODULES}/vscode-textmate AND EXISTS ${WELDC_TEST_NODE_MODULES}/vscode-oniguruma)
  add_test(NAME TextMateGrammar COMMAND ${WELDC_NODE} ${PROJECT_SOURCE_DIR}/tests/editor/textmate_check.js
           ${WELDC_TEST_NODE_MODULES})
else()
  add_test(NAME TextMateGrammar COMMAND ${CMAKE_COMMAND} -E echo
           "no node, or no vscode-textmate and vscode-oniguruma in ${WELDC_TEST_NODE_MODULES}: run scripts/install-deps")
  set_tests_properties(TextMateGrammar PROPERTIES WILL_FAIL TRUE)
endif()

# docs/editors.md's Neovim snippet, as written there, in a headless Neovim (Debian's neovim).
find_program(WELDC_NVIM nvim DOC "Neovim, for the editor snippet's test")
if(WELDC_NVIM)
  add_test(NAME NeovimSnippet COMMAND bash ${PROJECT_SOURCE_DIR}/tests/editor/neovim_run $<TARGET_FILE:weldc>)
  set_tests_properties(NeovimSnippet PROPERTIES TIMEOUT 180)
else()
  add_test(NAME NeovimSnippet COMMAND ${CMAKE_COMMAND} -E echo "no nvim: run scripts/install-deps")
  set_tests_properties(NeovimSnippet PROPERTIES WILL_FAIL TRUE)
endif()

# The dependency rule of docs/architecture.md, over every include of the code.
add_test(NAME DependencyRules COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-deps)

# The runtime as an installed CMake package, used by a project outside this tree (in the
# plain build: an instrumented library needs its sanitizers in the consumer too).
if(NOT WELDC_SANITIZE AND NOT WELDC_FUZZ)
  add_test(NAME InstalledPackage COMMAND bash ${PROJECT_SOURCE_DIR}/tests/package/run ${PROJECT_BINARY_DIR})
endif()

# Every touch and incremental move of the example block runs along its program's direction in
# the section's frame, on every controller back-end, read back as each controller reads it.
weldc_test(frames_test frames_test.cc)
target_link_libraries(frames_test PRIVATE weldc_driver)
target_compile_definitions(frames_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The standard library's vendor arms against their ROS-Industrial URDFs and published DH tables,
# moved by Orocos KDL, and their controllers' joint conventions by what physically moves.
weldc_kdl_test(vendor_arms_test vendor_arms_test.cc)

# Every standard program, taught on mini6, lints clean over its section type's ranges on the
# FANUC M-10iA, the KUKA KR 5 arc and the ABB IRB 1600 it is carried to (docs/robots.md gives the
# Yaskawa's and the UR10e's findings).
file(GLOB WELDC_STDLIB_PROGRAMS ${PROJECT_SOURCE_DIR}/stdlib/programs/*.weld)
add_test(NAME LintStdlibOnTheCleanVendorArms
         COMMAND $<TARGET_FILE:weldc> lint ${WELDC_STDLIB_PROGRAMS} --robots fanuc_m10ia,kuka_kr5_arc,abb_irb1600
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The reliability rounds' attacks, each as it was made (tests/faults/faults_test.cc).
weldc_test(faults_test faults/faults_test.cc)
target_link_libraries(faults_test PRIVATE weldc_driver)
target_compile_definitions(faults_test PRIVATE WELDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The address-space bound that stops a read which never ends: none under the sanitizers, whose
# shadow memory is reserved in terabytes.
if(WELDC_SANITIZE OR WELDC_FUZZ)
  set(WELDC_FAULTS_ADDRESS_LIMIT none)
else()
  set(WELDC_FAULTS_ADDRESS_LIMIT 2000000000)
endif()
add_test(NAME FaultsInputsThatNeverEnd COMMAND bash ${PROJECT_SOURCE_DIR}/tests/faults/inputs_that_never_end $<TARGET_FILE:weldc>
         ${WELDC_FAULTS_ADDRESS_LIMIT})
set_tests_properties(FaultsInputsThatNeverEnd PROPERTIES TIMEOUT 300)
