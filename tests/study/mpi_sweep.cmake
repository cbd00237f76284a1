# bhadyn sweep under MPI (issue 17, study/distributed.hpp): the same study run by one process and
# by `mpirun -np RANKS`; both must exit with 0 and write the same sweep.csv, ranking.csv and
# sweep.json byte for byte, except the wall-clock fields ("seconds" and the CSV's last column,
# Time) and the process layout ("threads", "ranks"), which are the only ones allowed to differ.
# cmake -DBHADYN=exe -DMPIEXEC=mpiexec -DRANKS=2 -DSTUDY=file -DOUT=dir [-DANALYSES=a,b] -P ...
foreach(v BHADYN MPIEXEC RANKS STUDY OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "mpi_sweep.cmake: -D${v}=... missing")
  endif()
endforeach()
if(NOT DEFINED ANALYSES)
  set(ANALYSES critical-speeds)
endif()
# mpirun refuses root without these (CI runs as root); harmless for other users.
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
file(REMOVE_RECURSE ${OUT})

execute_process(COMMAND ${BHADYN} sweep ${STUDY} --analyses ${ANALYSES} -o ${OUT}/single
                RESULT_VARIABLE rc_single OUTPUT_VARIABLE out_single ERROR_VARIABLE err_single)
if(NOT rc_single EQUAL 0)
  message(FATAL_ERROR "single process: exit ${rc_single}\n${out_single}\n${err_single}")
endif()
execute_process(COMMAND ${MPIEXEC} --oversubscribe -np ${RANKS} ${BHADYN} sweep ${STUDY}
                        --analyses ${ANALYSES} -o ${OUT}/mpi
                RESULT_VARIABLE rc_mpi OUTPUT_VARIABLE out_mpi ERROR_VARIABLE err_mpi)
if(NOT rc_mpi EQUAL 0)
  message(FATAL_ERROR "mpirun -np ${RANKS}: exit ${rc_mpi}\n${out_mpi}\n${err_mpi}")
endif()
# Every variant's progress line is printed once, by rank 0, with the rank that ran it.
string(REGEX MATCHALL "\n?\\[[0-9]+/[0-9]+\\] [^\n]*\\(rank [0-9]+\\)" lines "${err_mpi}")
list(LENGTH lines printed)
string(REGEX MATCH "\\[1/([0-9]+)\\]" first "${err_mpi}")
if(NOT first OR NOT printed EQUAL CMAKE_MATCH_1)
  message(FATAL_ERROR "mpirun: expected one progress line per variant with its rank:\n${err_mpi}")
endif()
math(EXPR last_rank "${RANKS} - 1")
string(FIND "${err_mpi}" "(rank ${last_rank})" on_last)
if(on_last LESS 0)
  message(FATAL_ERROR "mpirun: no variant ran on rank ${last_rank}:\n${err_mpi}")
endif()

foreach(f sweep.csv ranking.csv sweep.json)
  foreach(run single mpi)
    if(NOT EXISTS ${OUT}/${run}/${f})
      message(FATAL_ERROR "${run}: ${f} not written")
    endif()
    file(READ ${OUT}/${run}/${f} text)
    if(f MATCHES "csv$")
      string(REGEX REPLACE ",[^,\n]*\n" "\n" text "${text}")  # the Time column (last)
    else()
      string(REGEX REPLACE "\n *\"(seconds|threads|ranks)\": [^\n]*" "" text "${text}")
    endif()
    set(${run}_text "${text}")
  endforeach()
  string(LENGTH "${single_text}" n)
  if(n LESS 200)
    message(FATAL_ERROR "${f}: only ${n} characters:\n${single_text}")
  endif()
  if(NOT single_text STREQUAL mpi_text)
    file(WRITE ${OUT}/${f}.single ${single_text})
    file(WRITE ${OUT}/${f}.mpi ${mpi_text})
    message(FATAL_ERROR "${f} differs between 1 process and ${RANKS} ranks: compare "
                        "${OUT}/${f}.single and ${OUT}/${f}.mpi")
  endif()
endforeach()
message(STATUS "1 process and ${RANKS} ranks: identical sweep.csv, ranking.csv, sweep.json")
