# bhadyn sweep (issue 17, docs/file-format.md "Study files"). Exit code and output are checked
# together (bhadyn_cli_test).
set(bhadyn_lib_env "BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library")

# The shipped stabilizer study: 24 variants and the base, all run (critical speeds), ranked by the
# margin; the base row is the case's own operating speed (50 rpm = 5.23599 rad/s).
bhadyn_cli_test(sweep_example_stabilizer_study 0
  ARGS sweep ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-stabilizer-study.json --threads 2 --json -
  JSON failed = 0 rank_by = critical-margin variants.0.variant = base variants.0.status = ok
       variants.0.operating_speed_rad_s 5.2359 5.2360 variants.24.status = ok
  STDERR "\\[25/25\\]" LABELS "cli;example" ENV ${bhadyn_lib_env})

# One bad variant: named with its field, the other two still run; exit code 2.
bhadyn_cli_test(sweep_bad_variant_others_run 2
  ARGS sweep ${bhadyn_cli_data}/study/bad-variant-study.json --json -
  JSON failed = 1 variants.2.status = bad_input variants.2.field = bha[1].blades[0].od
       variants.1.status = ok variants.3.status = ok
  STDERR "sleeve over gauge: bad_input: bha\\[1\\]\\.blades\\[0\\]\\.od: variant 'sleeve over gauge'"
  ENV ${bhadyn_lib_env})

# A bad field of the study file: the file and the field, exit code 2, nothing runs.
bhadyn_cli_test(sweep_bad_study_field 2
  ARGS sweep ${bhadyn_cli_data}/study/bad-field-study.json
  STDERR "bad-field-study.json: variants\\[0\\]\\.changes\\[0\\]\\.distance_from_bit: .*parsecs"
  ENV ${bhadyn_lib_env})

# An analysis a sweep does not run: the option is named.
bhadyn_cli_test(sweep_bad_analysis 2
  ARGS sweep ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-stabilizer-study.json --analyses modal
  STDERR "--analyses: unknown analysis 'modal'" ENV ${bhadyn_lib_env})

# The outputs of -o DIR.
bhadyn_cli_test(sweep_output_files 2
  ARGS sweep ${bhadyn_cli_data}/study/bad-variant-study.json --analyses critical-speeds
       -o ${CMAKE_CURRENT_BINARY_DIR}/sweep_out --rank-by critical-margin
  FILES ${CMAKE_CURRENT_BINARY_DIR}/sweep_out/sweep.csv "Variant,Status,Operating speed \\[rpm\\]"
        ${CMAKE_CURRENT_BINARY_DIR}/sweep_out/ranking.csv "60 rpm"
        ${CMAKE_CURRENT_BINARY_DIR}/sweep_out/sweep.json "\"ranking\""
        ${CMAKE_CURRENT_BINARY_DIR}/sweep_out/sweep.h5 "HDF"
  ENV ${bhadyn_lib_env})

# Under MPI (BHADYN_MPI, study/distributed.hpp): mpirun as root needs the two OMPI_ALLOW_* (CI).
if(BHADYN_MPI)
  set(bhadyn_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # The 48-variant critical-speed study of tools/bench on 1 process and on 2 ranks: identical
  # tables and JSON (mpi_sweep.cmake names the timing fields it leaves out).
  add_test(NAME sweep_mpi_two_ranks_identical_to_one_process
           COMMAND ${CMAKE_COMMAND} -DBHADYN=$<TARGET_FILE:bhadyn> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DRANKS=2 -DSTUDY=${PROJECT_SOURCE_DIR}/tools/bench/sweep-48-variants.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi_sweep.cmake)
  # The shipped stabilizer study (25 variants) through critical speeds and statics on 2 ranks.
  add_test(NAME sweep_mpi_statics_identical_to_one_process
           COMMAND ${CMAKE_COMMAND} -DBHADYN=$<TARGET_FILE:bhadyn> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DRANKS=2 -DSTUDY=${PROJECT_SOURCE_DIR}/examples/motor-6.75in-stabilizer-study.json
                   -DANALYSES=critical-speeds,statics -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi_st
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi_sweep.cmake)
  set_tests_properties(sweep_mpi_two_ranks_identical_to_one_process
                       sweep_mpi_statics_identical_to_one_process
                       PROPERTIES LABELS "cli;mpi" ENVIRONMENT "${bhadyn_lib_env}")
  # A bad variant under MPI: variant 2 of 4 runs on rank 2 of 3 and is reported with its name,
  # its rank and the field; the others run; rank 0 prints it and exits 2.
  bhadyn_cli_test(sweep_mpi_bad_variant_reported_with_its_rank 2
    EXE ${MPIEXEC_EXECUTABLE}
    ARGS --oversubscribe -np 3 $<TARGET_FILE:bhadyn> sweep
         ${bhadyn_cli_data}/study/bad-variant-study.json --json -
    JSON failed = 1 variants.2.status = bad_input variants.2.field = bha[1].blades[0].od
         variants.1.status = ok variants.3.status = ok
    STDERR "sleeve over gauge \\(rank 2\\): bad_input: bha\\[1\\]\\.blades\\[0\\]\\.od"
    LABELS "cli;mpi" ENV ${bhadyn_lib_env})
  set_property(TEST sweep_mpi_bad_variant_reported_with_its_rank APPEND PROPERTY ENVIRONMENT
               ${bhadyn_mpi_env})
  # Rank 1 killed (SIGKILL) after its first variant: rank 0 names it, writes what it received with
  # the lost variants marked, and the job ends non-zero (mpi_rank_lost.sh).
  add_test(NAME sweep_mpi_lost_rank_is_reported
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi_rank_lost.sh ${MPIEXEC_EXECUTABLE}
                   $<TARGET_FILE:bhadyn> ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-stabilizer-study.json
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi_lost)
  set_tests_properties(sweep_mpi_lost_rank_is_reported PROPERTIES LABELS "cli;mpi"
                       ENVIRONMENT "${bhadyn_lib_env}")
endif()

# Ctrl-C during a sweep (SIGINT after 3 s, from coreutils' timeout, which passes the exit code on
# with --preserve-status): the running forced response finishes, the rest is cancelled, the
# outputs are written with "cancelled": true and the exit code is 130.
bhadyn_cli_test(sweep_ctrl_c_writes_the_finished_variants 130
  EXE timeout
  ARGS --preserve-status -s INT 3 $<TARGET_FILE:bhadyn> sweep
       ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-stabilizer-study.json
       --analyses critical-speeds,forced --threads 1 -o ${CMAKE_CURRENT_BINARY_DIR}/sweep_ctrl_c
  STDERR "interrupted: the finished variants are written"
  FILES ${CMAKE_CURRENT_BINARY_DIR}/sweep_ctrl_c/sweep.json "\"cancelled\": true"
        ${CMAKE_CURRENT_BINARY_DIR}/sweep_ctrl_c/sweep.csv ",cancelled,"
  ENV ${bhadyn_lib_env})
