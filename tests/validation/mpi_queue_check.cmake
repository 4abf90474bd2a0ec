# CTest validation.mpi-queue (cmake -P): a campaign tier run serially and under
# `mpirun -np 2` (the ranks sharing its runs, app/mpi_run_queue.hpp) into two fresh
# results folders gives the same campaign metrics and the same metrics for every run.
# Compared: each metric's name and value as written in metrics.json (the same double
# prints as the same text), except the throughput metrics (*_per_second), which measure
# the machine, not the physics; wall times are not metrics. Also checked: the serial run
# never starts MPI (it runs with an Open MPI setting under which MPI_Init aborts), rank 1
# ran a run of its own, each rank's progress lines carry its rank, and both exit alike.
#
# Variables: FBVV (the executable), MPIEXEC, MPIEXEC_NUMPROC_FLAG, MPIEXEC_FLAGS (the
# launcher's flags, separated by |), CAMPAIGN, TIER, WORK (a scratch folder, emptied first).
cmake_minimum_required(VERSION 3.25)
foreach(v FBVV MPIEXEC MPIEXEC_NUMPROC_FLAG CAMPAIGN TIER WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "mpi_queue_check: -D${v}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" MPIEXEC_FLAGS "${MPIEXEC_FLAGS}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# Serial: under this setting any MPI_Init fails ("pml framework ... not found").
set(ENV{OMPI_MCA_pml} "fbvv_no_such_component")
string(TIMESTAMP t0 "%s")
execute_process(COMMAND "${FBVV}" validate ${CAMPAIGN} --tier ${TIER} -q -o "${WORK}/serial"
                RESULT_VARIABLE serial_rc OUTPUT_VARIABLE serial_out ERROR_VARIABLE serial_err)
string(TIMESTAMP t1 "%s")
unset(ENV{OMPI_MCA_pml})
if(NOT serial_rc MATCHES "^[01]$")
  message(FATAL_ERROR "serial run failed (${serial_rc}):\n${serial_out}\n${serial_err}")
endif()

execute_process(COMMAND "${MPIEXEC}" ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_FLAGS} "${FBVV}" validate
                        ${CAMPAIGN} --tier ${TIER} -o "${WORK}/mpi"
                RESULT_VARIABLE mpi_rc OUTPUT_VARIABLE mpi_out ERROR_VARIABLE mpi_err)
string(TIMESTAMP t2 "%s")
math(EXPR serial_s "${t1} - ${t0}")
math(EXPR mpi_s "${t2} - ${t1}")
message(STATUS "serial ${serial_s} s (exit ${serial_rc}), mpirun -np 2 ${mpi_s} s (exit ${mpi_rc})")
if(NOT mpi_rc STREQUAL serial_rc)
  message(FATAL_ERROR "mpirun exit ${mpi_rc}, serial exit ${serial_rc}:\n${mpi_out}\n${mpi_err}")
endif()
if(NOT mpi_out MATCHES "\\[rank 1/2\\]    case [^\n]+ ran in")
  message(FATAL_ERROR "rank 1 ran no run of its own:\n${mpi_out}\n${mpi_err}")
endif()
# Each rank's stderr, its runs' progress lines too, carries its rank (app/rank_stderr.hpp).
foreach(r 0 1)
  if(NOT mpi_err MATCHES "\\[rank ${r}/2\\] fbvv run ${CAMPAIGN}-${TIER}-[^\n]+100.0 %")
    message(FATAL_ERROR "no progress line of rank ${r} with its prefix:\n${mpi_err}")
  endif()
endforeach()
if(NOT mpi_out MATCHES "\\[rank 0/2\\] ${CAMPAIGN} tier ${TIER}: [^\n]+ check\\(s\\) failed")
  message(FATAL_ERROR "rank 0 did not analyse:\n${mpi_out}\n${mpi_err}")
endif()

# Every folder with a metrics.json (the runs and campaign/) in the serial results.
set(root_s "${WORK}/serial/${CAMPAIGN}/${TIER}")
set(root_m "${WORK}/mpi/${CAMPAIGN}/${TIER}")
file(GLOB serial_results RELATIVE "${root_s}" "${root_s}/*/metrics.json")
list(LENGTH serial_results n_results)
if(n_results LESS 2 OR NOT "campaign/metrics.json" IN_LIST serial_results)
  message(FATAL_ERROR "serial results incomplete: ${serial_results}")
endif()
file(GLOB mpi_results RELATIVE "${root_m}" "${root_m}/*/metrics.json")
if(NOT mpi_results STREQUAL serial_results)
  message(FATAL_ERROR "result folders differ: serial ${serial_results}, mpirun ${mpi_results}")
endif()
set(compared 0)
foreach(rel IN LISTS serial_results)
  file(READ "${root_s}/${rel}" js)
  file(READ "${root_m}/${rel}" jm)
  string(JSON ns LENGTH "${js}" metrics)
  string(JSON nm LENGTH "${jm}" metrics)
  if(NOT ns EQUAL nm)
    message(FATAL_ERROR "${rel}: ${ns} metrics serially, ${nm} under mpirun")
  endif()
  math(EXPR last "${ns} - 1")
  foreach(k RANGE ${last})
    string(JSON name_s GET "${js}" metrics ${k} name)
    string(JSON name_m GET "${jm}" metrics ${k} name)
    if(NOT name_s STREQUAL name_m)
      message(FATAL_ERROR "${rel}: metric ${k} is ${name_s} serially, ${name_m} under mpirun")
    endif()
    if(name_s MATCHES "_per_second$")
      continue()
    endif()
    string(JSON value_s GET "${js}" metrics ${k} value)
    string(JSON value_m GET "${jm}" metrics ${k} value)
    if(NOT value_s STREQUAL value_m)
      message(FATAL_ERROR "${rel}: ${name_s} = ${value_s} serially, ${value_m} under mpirun")
    endif()
    math(EXPR compared "${compared} + 1")
  endforeach()
endforeach()
file(GLOB leftovers "${root_m}/.fbvv-staging-*")
if(leftovers)
  message(FATAL_ERROR "staging folders left: ${leftovers}")
endif()
message(STATUS "${compared} metric values identical in ${n_results} results "
               "(campaign/ and every run)")
