# static_assert-only: compiling is the test; the executable runs one trivial gtest so CTest records it.
lvtraj_add_test(test_static static_test.cpp)

# Compile-fail test: a vehicle part with its apply() misspelt (misspelt_part.cpp) is a compile error, not a part
# silently left out of the flight: the compiler must reject the problem made of it, naming the vehicle part's
# missing member. The same file with the member spelt right must compile (so the failure is the misspelling's).
set(_static_compile ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include)
foreach(_dependency Eigen3::Eigen Boost::headers)
  list(APPEND _static_compile "-I$<JOIN:$<TARGET_PROPERTY:${_dependency},INTERFACE_INCLUDE_DIRECTORIES>,$<SEMICOLON>-I>")
endforeach()
add_test(NAME static_misspelt_part_rejected
         COMMAND ${_static_compile} ${CMAKE_CURRENT_SOURCE_DIR}/misspelt_part.cpp COMMAND_EXPAND_LISTS)
set_tests_properties(static_misspelt_part_rejected PROPERTIES PASS_REGULAR_EXPRESSION "vehicle_part_members")
add_test(NAME static_misspelt_part_control
         COMMAND ${_static_compile} -DLVTRAJ_SPELT_RIGHT ${CMAKE_CURRENT_SOURCE_DIR}/misspelt_part.cpp COMMAND_EXPAND_LISTS)
