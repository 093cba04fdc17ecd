# A flight without dense output, and one evaluation of the direct method's problem, allocate nothing.
# Nor do the exact derivatives (sensitivity_allocation_test.cpp).
# The executable replaces the global operator new/delete with counting versions.
# Nor does gradient_projection's solve on a problem sized at run time (optimize_allocation_test.cpp, its own
# translation unit: no flight in it, so editing it does not recompile the flights).
lvtraj_add_test(test_allocation allocation_test.cpp sequence_allocation_test.cpp sensitivity_allocation_test.cpp
                optimize_allocation_test.cpp)
set_source_files_properties(optimize_allocation_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
