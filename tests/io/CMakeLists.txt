# Runs each example into a scratch directory (CTest fixtures), then checks what it wrote: the CSV columns, the JSON
# fields docs/paper.md documents, and the PNG figures.
lvtraj_add_test(test_output_files output_files_test.cpp)  # io::staged_outputs: all-or-nothing output files

if(NOT LVTRAJ_BUILD_EXAMPLES OR NOT TARGET lvtraj_command)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/example-output)
foreach(example vls1 ariane5 vls_alfa)
  add_test(NAME example_${example}_runs COMMAND ${CMAKE_COMMAND} -E env $<TARGET_FILE:${example}> --out ${_out}/${example})
  set_tests_properties(example_${example}_runs PROPERTIES FIXTURES_SETUP example_outputs TIMEOUT 300)
endforeach()
add_executable(test_outputs outputs_test.cpp)
target_link_libraries(test_outputs PRIVATE lvtraj::lvtraj GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(test_outputs DISCOVERY_MODE PRE_TEST
                     PROPERTIES FIXTURES_REQUIRED example_outputs ENVIRONMENT LVTRAJ_EXAMPLE_OUTPUT=${_out})

# Every example's command line fed bad input: exit codes, messages, previous outputs untouched.
add_executable(test_bad_input_cli bad_input_cli_test.cpp)
target_compile_features(test_bad_input_cli PRIVATE cxx_std_20)
target_link_libraries(test_bad_input_cli PRIVATE GTest::gtest_main)
target_compile_definitions(test_bad_input_cli PRIVATE LVTRAJ_VLS1_EXE="$<TARGET_FILE:vls1>"
                           LVTRAJ_ARIANE5_EXE="$<TARGET_FILE:ariane5>" LVTRAJ_VLS_ALFA_EXE="$<TARGET_FILE:vls_alfa>"
                           LVTRAJ_DISPERSIONS_EXE="$<TARGET_FILE:dispersions>" LVTRAJ_LVTRAJ_EXE="$<TARGET_FILE:lvtraj_command>"
                           LVTRAJ_L75_DESIGN_EXE="$<TARGET_FILE:l75_design>"
                           LVTRAJ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_bad_input_cli vls1 ariane5 vls_alfa dispersions lvtraj_command l75_design)
gtest_discover_tests(test_bad_input_cli DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)
