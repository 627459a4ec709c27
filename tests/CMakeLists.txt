find_package(GTest QUIET)
gravelsph_require(GTest_FOUND libgtest-dev)
include(GoogleTest)

# Unit tests (seconds): one ctest entry per TEST.
file(GLOB GRAVELSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(FILTER GRAVELSPH_UNIT_TESTS EXCLUDE REGEX ".*/test_verification_.*")
# The tests of the mesh and the particle pressure equation need the incompressible scheme's libraries.
set(GRAVELSPH_ISPH_UNIT_TESTS test_mesh_transfer.cpp test_particle_ppe.cpp test_poisson_operator.cpp
    test_projection.cpp)
if(NOT GRAVELSPH_WITH_ISPH)
  foreach(t ${GRAVELSPH_ISPH_UNIT_TESTS})
    list(REMOVE_ITEM GRAVELSPH_UNIT_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/${t})
  endforeach()
endif()
add_executable(gravelsph_tests ${GRAVELSPH_UNIT_TESTS})
target_link_libraries(gravelsph_tests PRIVATE gravelsph_study GTest::gtest GTest::gtest_main)
target_compile_definitions(gravelsph_tests PRIVATE GRAVELSPH_DATA_DIR="${CMAKE_SOURCE_DIR}/data/reference")
# Passive OpenMP waiting: ctest runs tests side by side, and spinning threads would steal each other's cores.
gtest_discover_tests(gravelsph_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120
                     ENVIRONMENT OMP_WAIT_POLICY=passive)

# Verification cases (coarse resolution): each file runs one simulation and checks several
# properties of it, so each suite is one ctest entry and the simulation runs once.
file(GLOB GRAVELSPH_VERIFICATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_verification_*.cpp)
add_executable(gravelsph_verification ${GRAVELSPH_VERIFICATION_TESTS})
target_link_libraries(gravelsph_verification PRIVATE gravelsph_study GTest::gtest GTest::gtest_main)
target_compile_definitions(gravelsph_verification PRIVATE GRAVELSPH_DATA_DIR="${CMAKE_SOURCE_DIR}/data/reference")
foreach(src ${GRAVELSPH_VERIFICATION_TESTS})
  file(STRINGS ${src} suites REGEX "^TEST\\(Verification[A-Za-z]+,")
  list(TRANSFORM suites REPLACE "^TEST\\((Verification[A-Za-z]+),.*" "\\1")
  list(REMOVE_DUPLICATES suites)
  if(NOT GRAVELSPH_WITH_ISPH)  # the suites that run the incompressible scheme (Taylor-Green's case is one)
    list(FILTER suites EXCLUDE REGEX "Isph|ParticlePpe|TaylorGreen")
  endif()
  foreach(suite ${suites})
    add_test(NAME ${suite} COMMAND gravelsph_verification --gtest_filter=${suite}.* --gtest_color=no)
    set_tests_properties(${suite} PROPERTIES LABELS verification TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=passive)
  endforeach()
endforeach()

# A run killed with SIGKILL and resumed from its checkpoint gives the uninterrupted run bit-for-bit.
add_test(NAME Checkpoint.ResumedRunMatchesUninterrupted
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_resume_matches.sh $<TARGET_FILE:gravelsph> ${CMAKE_SOURCE_DIR})
set_tests_properties(Checkpoint.ResumedRunMatchesUninterrupted PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# The MPI runs and the study of both schemes need the incompressible scheme.
if(GRAVELSPH_WITH_ISPH)
  # The PETSc solve on 1 and 2 MPI ranks gives the same pressure (runs under mpirun).
  add_executable(gravelsph_mpi_same_pressure mpi_same_pressure.cpp)
  target_link_libraries(gravelsph_mpi_same_pressure PRIVATE gravelsph_mesh)
  if(MPIEXEC_EXECUTABLE)
    add_test(NAME PetscSolve.SameOnOneAndTwoRanks
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 2
                     $<TARGET_FILE:gravelsph_mpi_same_pressure> 2)
    set_tests_properties(PetscSolve.SameOnOneAndTwoRanks PROPERTIES LABELS unit TIMEOUT 120
                         ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  endif()

  # The whole program under mpirun: 2 ranks give the run of one, and only the first writes.
  if(MPIEXEC_EXECUTABLE)
    add_test(NAME MpiRun.TwoRanksGiveTheRunOfOne
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_matches_serial.sh $<TARGET_FILE:gravelsph>
                     ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
    set_tests_properties(MpiRun.TwoRanksGiveTheRunOfOne PROPERTIES LABELS unit TIMEOUT 300
                         ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  endif()

  # `gravelsph study` on a tiny study: the table with both variants, a second invocation that runs
  # nothing, and an interrupted study that resumes its run.
  add_test(NAME Study.RunsVariantsAndWritesTheTable
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_runs_variants.sh $<TARGET_FILE:gravelsph> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Study.RunsVariantsAndWritesTheTable PROPERTIES LABELS unit TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endif()

# gravelsph.load_run (python/gravelsph) on a coarse dam break and a standing wave that the program runs.
add_test(NAME LoadRun.ReadsTheSeriesSnapshotsAndSummariesOfARun
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/load_run_reads_a_run.py $<TARGET_FILE:gravelsph>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(LoadRun.ReadsTheSeriesSnapshotsAndSummariesOfARun PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# `cmake --install` into a temporary prefix; the installed program checks, runs and reports a coarse
# open channel from another folder, with the installed scripts and package.
add_test(NAME Install.InstalledProgramRunsAndReportsFromAnotherFolder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_program_reports.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Install.InstalledProgramRunsAndReportsFromAnotherFolder PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# The report of a coarse B1-Q90 (tests/report_paper_rows.sh SCENARIO): the paper's rows for the paper's
# inputs only, and the outlet wall in the verdict.
function(gravelsph_report name scenario)
  add_test(NAME Report.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_paper_rows.sh $<TARGET_FILE:gravelsph>
                                       ${CMAKE_SOURCE_DIR} ${scenario})
  set_tests_properties(Report.${name} PROPERTIES LABELS unit TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endfunction()
gravelsph_report(APaperCaseShowsThePaperRowsAndTheExperimentsDepth paper)
gravelsph_report(AModifiedCaseShowsNoPaperRowAndItsOwnDischarge modified)
gravelsph_report(AnOutletWallStillUnderControlIsNotSteady moving_wall)

# Faults of a run and its folder (tests/run_folder_faults.sh SCENARIO), each on a coarse still-water run.
function(gravelsph_fault name scenario)
  add_test(NAME RunFolderFaults.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_folder_faults.sh
                                                $<TARGET_FILE:gravelsph> ${CMAKE_SOURCE_DIR} ${scenario})
  set_tests_properties(RunFolderFaults.${name} PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endfunction()
gravelsph_fault(AFullDiskStopsTheRunAndLosesNothing full_disk)
gravelsph_fault(AKillDuringACheckpointWriteLosesNothing kill_in_checkpoint)
gravelsph_fault(ResumeFallsBackFromADamagedCheckpoint damaged_checkpoint)
gravelsph_fault(AFolderBeingWrittenIsRefused locked_folder)
gravelsph_fault(OverwriteRefusesTheUsersFiles overwrite_foreign)
gravelsph_fault(ResumeRefusesAnEditedCase edited_case)
gravelsph_fault(ThreadsBeyondTheMachineAreRefused too_many_threads)

# The command line's contract (tests/exit_codes.sh SCENARIO): the exit status of every command, --version.
add_test(NAME ExitCodes.EveryCommandFollowsTheContract
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes.sh $<TARGET_FILE:gravelsph> ${CMAKE_SOURCE_DIR} contract)
add_test(NAME ExitCodes.VersionNamesTheVersionAndTheCommit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes.sh $<TARGET_FILE:gravelsph> ${CMAKE_SOURCE_DIR} version)
set_tests_properties(ExitCodes.EveryCommandFollowsTheContract ExitCodes.VersionNamesTheVersionAndTheCommit
                     PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# The hostile-input corpus (tests/hostile/, expected.tsv): check and run refuse each file alike.
add_test(NAME HostileInputs.CheckAndRunRefuseEachAlike
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.sh $<TARGET_FILE:gravelsph> ${CMAKE_SOURCE_DIR})
set_tests_properties(HostileInputs.CheckAndRunRefuseEachAlike PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
