lvtraj_add_test(test_simulate staging_test.cpp bad_input_test.cpp flight_test.cpp)
lvtraj_add_test(test_path path_test.cpp)
