find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)  # examples/dispersions parses its own options

# Each example is one short program of the C++ API; their command line and outputs come from lvtraj_report
# (apps/support/report.hpp), compiled once.
function(lvtraj_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lvtraj_report Threads::Threads)
endfunction()

lvtraj_add_example(vls1 vls1/main.cpp)
lvtraj_add_example(vls_alfa vls_alfa/main.cpp)
lvtraj_add_example(ariane5 ariane5/main.cpp)
lvtraj_add_example(dispersions dispersions/main.cpp)
target_link_libraries(dispersions PRIVATE lvtraj_dispersion_runner CLI11::CLI11)
# VLS-Alfa's upper stage designed from its components.
lvtraj_add_example(l75_design l75_design/main.cpp)
