find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)  # header-only command-line parser (Debian libcli11-dev)

function(lvtraj_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lvtraj::lvtraj nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
endfunction()

lvtraj_add_example(vls1 vls1/main.cpp)
lvtraj_add_example(vls_alfa vls_alfa/main.cpp)
lvtraj_add_example(ariane5 ariane5/main.cpp)

# The dispersion campaigns (examples/dispersions on the type list, `lvtraj dispersions DECK` on a deck) share one
# runner: one process by default; over MPI ranks when Open MPI is found (Debian libopenmpi-dev, openmpi-bin) and
# the program is started by mpirun. Only the runner includes MPI.
add_library(lvtraj_dispersion_runner STATIC common/dispersion_runner.cpp)
target_link_libraries(lvtraj_dispersion_runner PUBLIC lvtraj::lvtraj nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(lvtraj_dispersion_runner PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lvtraj_dispersion_runner PRIVATE LVTRAJ_WITH_MPI=1)
endif()
lvtraj_add_example(dispersions dispersions/main.cpp)
target_link_libraries(dispersions PRIVATE lvtraj_dispersion_runner)

# The `lvtraj` command: missions from a JSON deck, installed as bin/lvtraj.
lvtraj_add_example(lvtraj_command lvtraj/main.cpp lvtraj/optimise.cpp lvtraj/hybrid.cpp lvtraj/path.cpp lvtraj/elliptic.cpp lvtraj/elements.cpp
                    lvtraj/inclined.cpp lvtraj/phased.cpp
                    lvtraj/sweep.cpp lvtraj/dispersions.cpp)
target_link_libraries(lvtraj_command PRIVATE lvtraj_dispersion_runner)
set_target_properties(lvtraj_command PROPERTIES OUTPUT_NAME lvtraj UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
# The direct method's problems are compiled once for the three files that solve them (optimise, its hybrid
# continuation and the campaign's nominal: one unity translation unit, 44 CPU-s instead of 113); the table shapes,
# the polynomial pitch with path limits (path.cpp) or to an elliptic orbit (elliptic.cpp), the per-phase steering (phased.cpp) and the command line keep their own translation units (they share
# no problem).
set_source_files_properties(lvtraj/optimise.cpp lvtraj/hybrid.cpp lvtraj/dispersions.cpp PROPERTIES UNITY_GROUP direct)
install(TARGETS lvtraj_command RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY missions/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lvtraj/missions FILES_MATCHING PATTERN "*.json")

# VLS-Alfa's upper stage designed from its components.
lvtraj_add_example(l75_design l75_design/main.cpp)
