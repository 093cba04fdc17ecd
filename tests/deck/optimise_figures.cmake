# `lvtraj optimise` on a deck gives its figures (run by ctest with cmake -P; tests/deck/CMakeLists.txt).
#   -DLVTRAJ=<the lvtraj executable> -DDECK=<deck> -DOUT=<a fresh output directory> [-DSET=key=value[;key=value...]]
#   -DCHECKS=<key>:<low>:<high>;...   each a JSON path in DECK_optimise.json (dots between levels) whose number must
#                                      lie in [low, high]
# Also: exit 0, the optimiser converged (or stalled at the noise floor: at_optimum, exit 0).
if(NOT CHECKS)
  message(FATAL_ERROR "no -DCHECKS (cmake reads -D only before -P)")
endif()
file(REMOVE_RECURSE ${OUT})
set(_args optimise ${DECK} --out ${OUT} --no-plots)
foreach(s IN LISTS SET)
  list(APPEND _args --set ${s})
endforeach()
execute_process(COMMAND ${LVTRAJ} ${_args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit code ${rc}:\n${out}\n${err}")
endif()
get_filename_component(stem ${DECK} NAME_WE)
file(READ ${OUT}/${stem}_optimise.json js)
foreach(check ${CHECKS})
  string(REPLACE ":" ";" parts "${check}")
  list(GET parts 0 key)
  list(GET parts 1 low)
  list(GET parts 2 high)
  string(REPLACE "." ";" path "${key}")
  string(JSON value GET "${js}" ${path})
  # CMake compares numbers as doubles
  if(value LESS low OR value GREATER high)
    message(FATAL_ERROR "${key} = ${value}: not in [${low}, ${high}]")
  endif()
  message(STATUS "${key} = ${value} in [${low}, ${high}]")
endforeach()
