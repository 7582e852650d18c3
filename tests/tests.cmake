# Test registration: one executable per module under tests/unit, plus validation and
# regression drivers. Every test runs under ctest, and again in the sanitizer build.
set(TEST_ENV "CMOCKA_MESSAGE_OUTPUT=stdout;ABEAM_SOURCE_DIR=${CMAKE_SOURCE_DIR};ABEAM_BIN=$<TARGET_FILE:abeam>;ABEAM_FAULTS_BIN=$<TARGET_FILE:abeam-faults>;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")

# abeam-faults: the command line with its allocations made to fail on request
# (cli/abeam.c, ABEAM_FAULTS), for test_cli's end-to-end out-of-memory checks.
add_executable(abeam-faults ${CLI_SOURCES})
target_compile_options(abeam-faults PRIVATE ${ABEAM_STRICT})
target_compile_definitions(abeam-faults PRIVATE ABEAM_FAULTS=1 ABEAM_VERSION="${PROJECT_VERSION}"
                           ABEAM_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/lib/abeam"
                           ABEAM_DATA_DIR="${CMAKE_SOURCE_DIR}/scenarios")
target_link_libraries(abeam-faults PRIVATE abeam_opt abeam_scen abeam_out ${CMAKE_DL_LIBS})

# Every test runs through tests/launch, which prefixes $ABEAM_TEST_LAUNCHER (valgrind in
# .ci/memcheck) when it is set.
set(ABEAM_LAUNCH ${CMAKE_SOURCE_DIR}/tests/launch)

function(abeam_unit_test name)
  add_executable(${name} ${CMAKE_SOURCE_DIR}/tests/unit/${name}.c ${CMAKE_SOURCE_DIR}/tests/testutil.c)
  target_link_libraries(${name} PRIVATE ${ARGN} PkgConfig::CMOCKA)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  add_test(NAME unit/${name} COMMAND ${ABEAM_LAUNCH} $<TARGET_FILE:${name}>)
  set_tests_properties(unit/${name} PROPERTIES ENVIRONMENT "${TEST_ENV}" TIMEOUT 300)
endfunction()

file(GLOB UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/test_*.c)
# test_ctl_registry is built with a law of the test suite's own and the registry with its
# one extra line (tests/unit/laws/), standing in for the library's sim/ctl_registry.c
list(REMOVE_ITEM UNIT_TESTS ${CMAKE_SOURCE_DIR}/tests/unit/test_ctl_registry.c)
add_executable(test_ctl_registry ${CMAKE_SOURCE_DIR}/tests/unit/test_ctl_registry.c
               ${CMAKE_SOURCE_DIR}/tests/unit/laws/ctl_relay.c ${CMAKE_SOURCE_DIR}/tests/unit/laws/ctl_registry_relay.c
               ${CMAKE_SOURCE_DIR}/tests/testutil.c)
target_link_libraries(test_ctl_registry PRIVATE abeam_opt abeam_scen abeam_out PkgConfig::CMOCKA)
target_include_directories(test_ctl_registry PRIVATE ${CMAKE_SOURCE_DIR})
add_test(NAME unit/test_ctl_registry COMMAND ${ABEAM_LAUNCH} $<TARGET_FILE:test_ctl_registry>)
set_tests_properties(unit/test_ctl_registry PROPERTIES ENVIRONMENT "${TEST_ENV}" TIMEOUT 300)
# the tests that run the Ipopt back-end link its table directly (the CLI loads it as a module)
set(IPOPT_TESTS test_backend test_study test_sens)
foreach(src ${UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  set(extra)
  if(name IN_LIST IPOPT_TESTS)
    set(extra abeam_ipopt_static)
  endif()
  if(TARGET abeam_plot_static)
    abeam_unit_test(${name} abeam_opt abeam_scen abeam_out abeam_plot_static ${extra})
  else()
    abeam_unit_test(${name} abeam_opt abeam_scen abeam_out ${extra})
  endif()
endforeach()

# test_sec2d checks the fast 2-D section kernel against the reference (panel-by-panel) kernel
# it replaced, kept in the test suite only
target_sources(test_sec2d PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/ref/sec2d_ref.c)

# The allocation-fault sweeps fail every allocation of the loaders and runs in turn:
# checked for leaks by the sanitizer build, left out of valgrind (.ci/memcheck), where
# they would take minutes for what ASan already sees.
set_tests_properties(unit/test_ab_alloc PROPERTIES LABELS faults)
# The studies' tests run thousands of worlds through the paths test_world and test_run
# check alone: checked by the sanitizer build, left out of valgrind (minutes there).
# Their time limit is the sanitizer build's: test_study takes about 4 minutes there
# beside the other tests on 2 cores (half a minute in a normal build).
set_tests_properties(unit/test_study unit/test_backend unit/test_evaluate unit/test_plan unit/test_cli_plan unit/test_sens PROPERTIES
                     LABELS study TIMEOUT 900)
# The quadrature kernels' tests (the interaction integrals and their table, the 2-D
# sections' panel method, the sea spectra's integrals, the wave-load tables and the
# sections' momentum balance) are millions of evaluations on arrays of fixed size: under
# valgrind 5 of its 7 minutes, and the wave kernels 3.3 minutes of processor time more,
# for what the sanitizer build checks too (out of bounds, UB) and their own convergence
# tests would show (an uninitialised entry is not a converging one).
set_tests_properties(unit/test_nt unit/test_nt_table unit/test_sec2d unit/test_seas unit/test_waves
                     unit/test_drift_long PROPERTIES LABELS kernels)
# The longest tests first (ctest's COST: in a fresh tree there is no timing to order by),
# so that on 2 cores the others run beside them instead of after.
set_tests_properties(unit/test_study PROPERTIES COST 1000)
set_tests_properties(unit/test_plan unit/test_cli_plan unit/test_cli PROPERTIES COST 500)

# Validation against published figures: tests/validation/test_validate_*.c
file(GLOB VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/validation/test_validate_*.c)
foreach(src ${VALIDATION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_SOURCE_DIR}/tests/testutil.c)
  target_link_libraries(${name} PRIVATE abeam_opt abeam_scen abeam_out PkgConfig::CMOCKA)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  add_test(NAME validation/${name} COMMAND ${ABEAM_LAUNCH} $<TARGET_FILE:${name}>)
  set_tests_properties(validation/${name} PROPERTIES ENVIRONMENT "${TEST_ENV}" TIMEOUT 600 LABELS validation)
endforeach()

# Regression runs of the paper's scenarios: tests/regression/test_*.c
file(GLOB REGRESSION_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/regression/test_*.c)
foreach(src ${REGRESSION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_SOURCE_DIR}/tests/testutil.c)
  target_link_libraries(${name} PRIVATE abeam_opt abeam_scen abeam_out PkgConfig::CMOCKA)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  add_test(NAME regression/${name} COMMAND ${ABEAM_LAUNCH} $<TARGET_FILE:${name}>)
  set_tests_properties(regression/${name} PROPERTIES ENVIRONMENT "${TEST_ENV}" TIMEOUT 600 LABELS regression)
endforeach()

# The soak (tests/soak/soak.c): randomised scenarios end to end. ctest runs 30 of them;
# `build-asan/bin/soak 10000` is the long run of issue 6 (docs/hostile-inputs.md).
add_executable(soak ${CMAKE_SOURCE_DIR}/tests/soak/soak.c)
target_link_libraries(soak PRIVATE abeam_opt)
target_include_directories(soak PRIVATE ${CMAKE_SOURCE_DIR})
add_test(NAME soak/short COMMAND ${ABEAM_LAUNCH} $<TARGET_FILE:soak> 30 1)
set_tests_properties(soak/short PROPERTIES ENVIRONMENT "${TEST_ENV}" TIMEOUT 600 LABELS soak)

# MPI (-DABEAM_MPI=ON): `mpirun -n 2 abeam sweep` (and plan) against a one-rank run, byte for byte
# (tests/mpi/). Label mpi. Not in a sanitizer build: Open MPI 4.1.4 leaks at MPI_Init and
# MPI_Finalize (libopen-pal, libmpi and MCA components unloaded by then, which no
# suppression by library can name), so LeakSanitizer fails every 2-rank run there.
if(ABEAM_MPI AND NOT SANITIZE AND NOT FUZZ)
  add_executable(test_mpi_sweep ${CMAKE_SOURCE_DIR}/tests/mpi/test_mpi_sweep.c ${CMAKE_SOURCE_DIR}/tests/testutil.c)
  target_link_libraries(test_mpi_sweep PRIVATE abeam_opt abeam_scen abeam_out PkgConfig::CMOCKA)
  target_include_directories(test_mpi_sweep PRIVATE ${CMAKE_SOURCE_DIR})
  add_test(NAME mpi/test_mpi_sweep COMMAND ${ABEAM_LAUNCH} $<TARGET_FILE:test_mpi_sweep>)
  set_tests_properties(mpi/test_mpi_sweep PROPERTIES ENVIRONMENT "${TEST_ENV};ABEAM_MPIEXEC=${MPIEXEC_EXECUTABLE}"
                       TIMEOUT 120 LABELS mpi)
  # `mpirun -n 2 abeam plan` against a one-rank plan (docs/cluster.md §7): two plans of
  # the shortened overtaking, about 40 s of CPU
  add_executable(test_mpi_plan ${CMAKE_SOURCE_DIR}/tests/mpi/test_mpi_plan.c ${CMAKE_SOURCE_DIR}/tests/testutil.c)
  target_link_libraries(test_mpi_plan PRIVATE abeam_opt abeam_scen abeam_out PkgConfig::CMOCKA)
  target_include_directories(test_mpi_plan PRIVATE ${CMAKE_SOURCE_DIR})
  add_test(NAME mpi/test_mpi_plan COMMAND ${ABEAM_LAUNCH} $<TARGET_FILE:test_mpi_plan>)
  set_tests_properties(mpi/test_mpi_plan PROPERTIES ENVIRONMENT "${TEST_ENV};ABEAM_MPIEXEC=${MPIEXEC_EXECUTABLE}"
                       TIMEOUT 600 LABELS "mpi;study")
endif()
