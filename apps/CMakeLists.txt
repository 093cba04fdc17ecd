find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 2 CONFIG REQUIRED)  # header-only command-line parser (Debian libcli11-dev)

# The programs' command line, outputs and figures (support/report.hpp), compiled once for the examples and the
# `lvtraj` command: CLI11 and the output code are compiled in report.cpp, not in every program's units.
add_library(lvtraj_report STATIC support/report.cpp)
target_include_directories(lvtraj_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lvtraj_report PUBLIC lvtraj::lvtraj nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11)

# The dispersion campaigns (examples/dispersions on the type list, `lvtraj dispersions DECK` on a deck) share one
# runner: one process by default; over MPI ranks when Open MPI is found (Debian libopenmpi-dev, openmpi-bin) and
# the program is started by mpirun. Only the runner includes MPI.
add_library(lvtraj_dispersion_runner STATIC support/dispersion_runner.cpp)
target_link_libraries(lvtraj_dispersion_runner PUBLIC lvtraj_report Threads::Threads PRIVATE CLI11::CLI11)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(lvtraj_dispersion_runner PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lvtraj_dispersion_runner PRIVATE LVTRAJ_WITH_MPI=1)
endif()

if(NOT LVTRAJ_BUILD_APPS)
  return()
endif()
# The `lvtraj` command: missions from a JSON deck, installed as bin/lvtraj with the example decks.
add_executable(lvtraj_command lvtraj/main.cpp lvtraj/optimise.cpp lvtraj/hybrid.cpp lvtraj/path.cpp lvtraj/elliptic.cpp
               lvtraj/elements.cpp lvtraj/inclined.cpp lvtraj/phased.cpp lvtraj/sweep.cpp lvtraj/dispersions.cpp)
target_link_libraries(lvtraj_command PRIVATE lvtraj_dispersion_runner CLI11::CLI11 Threads::Threads)
set_target_properties(lvtraj_command PROPERTIES OUTPUT_NAME lvtraj UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
# The direct method's problems are compiled once for the three files that solve them (optimise, its hybrid
# continuation and the campaign's nominal, which also compiles the deck parser for the whole command: one unity
# translation unit); the table shapes, the polynomial pitch with path limits (path.cpp) or to an elliptic orbit
# (elliptic.cpp), the per-phase steering (phased.cpp) and the command line keep their own units (they share no problem).
set_source_files_properties(lvtraj/optimise.cpp lvtraj/hybrid.cpp lvtraj/dispersions.cpp PROPERTIES UNITY_GROUP direct)
install(TARGETS lvtraj_command RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/missions/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lvtraj/missions
        FILES_MATCHING PATTERN "*.json")
