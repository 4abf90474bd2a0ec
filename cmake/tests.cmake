# Unit tests: one GoogleTest executable per solver module, from tests/<path>/,
# each test labelled `unit`. The hostile-input suite (tests/hostile/: the fbvv
# program driven with malformed, out-of-range and adversarial input and files) is
# one executable labelled `hostile`. Verification cases: one CTest test per file in
# verification/, labelled `verification`, run through `fbvv verify --only`.
#
# Every test runs single-threaded unless it sets its own thread count, and OpenMP
# threads sleep rather than spin while waiting: CTest runs two tests at once on the two
# cores, and spinning threads of a test that does use two slow the other down many
# times over (on a CPU-quota machine, beyond the 600 s timeout).
# (Two properties of one value each: gtest_discover_tests passes no list values.)
set(FBVV_TEST_ENVIRONMENT ENVIRONMENT OMP_NUM_THREADS=1
                          ENVIRONMENT_MODIFICATION OMP_WAIT_POLICY=set:PASSIVE)
if(FBVV_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(FBVV_TEST_MODULES
      common:common stats:stats results:results
      solver/core:core solver/io:io solver/contact:contact solver/dem:dem solver/laws:laws
      solver/analysis:analysis solver/fluid:fluid solver/coupling:coupling solver/sim:sim
      reports:report app:app hostile:hostile validation:validation bench:bench)
  foreach(pair IN LISTS FBVV_TEST_MODULES)
    string(REPLACE ":" ";" parts ${pair})
    list(GET parts 0 dir)
    list(GET parts 1 lib)
    file(GLOB_RECURSE _tsrc CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${dir}/*.cpp)
    if(NOT _tsrc)
      continue()
    endif()
    set(exe test_${lib})
    add_executable(${exe} ${_tsrc})
    set(_labels unit)
    if(lib STREQUAL "hostile")
      set(_labels hostile)
    endif()
    if(lib STREQUAL "app" OR lib STREQUAL "hostile")
      target_link_libraries(${exe} PRIVATE fbvv_sim fbvv_report GTest::gtest_main)
      if(lib STREQUAL "app")
        # The one app unit that is tested in-process (the rest through the fbvv binary).
        target_sources(${exe} PRIVATE ${CMAKE_SOURCE_DIR}/app/rank_stderr.cpp)
        target_include_directories(${exe} PRIVATE ${CMAKE_SOURCE_DIR})
      endif()
      target_compile_definitions(${exe} PRIVATE FBVV_EXE="$<TARGET_FILE:fbvv>" FBVV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      add_dependencies(${exe} fbvv)
    else()
      target_link_libraries(${exe} PRIVATE fbvv_${lib} GTest::gtest_main GTest::gmock)
      target_compile_definitions(${exe} PRIVATE FBVV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    endif()
    gtest_discover_tests(${exe} PROPERTIES LABELS ${_labels} ${FBVV_TEST_ENVIRONMENT}
                         DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
endif()

# Sanitized builds run ~10x slower: the coupled beds need longer than 300 s there.
if(FBVV_SANITIZE)
  set(FBVV_CASE_TIMEOUT 3600)
else()
  set(FBVV_CASE_TIMEOUT 300)
endif()
file(GLOB FBVV_VERIFICATION_CASES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/cases/*.cpp)
foreach(src IN LISTS FBVV_VERIFICATION_CASES)
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" case_id ${stem})
  add_test(NAME verification.${case_id}
           COMMAND fbvv verify --only ${case_id} -o ${CMAKE_BINARY_DIR}/results/verification)
  set_tests_properties(verification.${case_id} PROPERTIES LABELS verification TIMEOUT ${FBVV_CASE_TIMEOUT}
                                                       ${FBVV_TEST_ENVIRONMENT})
endforeach()

# Validation campaigns: the smoke tier of each, labelled `validation`, run and gated
# against its committed baseline (the standard and full tiers are run by hand:
# docs/validation.md).
file(GLOB FBVV_CAMPAIGN_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/validation/*/campaign.toml)
foreach(file IN LISTS FBVV_CAMPAIGN_FILES)
  get_filename_component(dir ${file} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  set(_out ${CMAKE_BINARY_DIR}/results/validation)
  add_test(NAME validation.${name}.smoke
           COMMAND sh -c "\"$0\" validate ${name} --tier smoke --rerun -q -o ${_out} && \"$0\" gate --baseline ${CMAKE_SOURCE_DIR}/validation/baselines/${name}-smoke.json --acceptance ${dir}/acceptance.toml -i ${_out}/${name}/smoke/campaign"
                   $<TARGET_FILE:fbvv>)
  set_tests_properties(validation.${name}.smoke PROPERTIES LABELS validation TIMEOUT ${FBVV_CASE_TIMEOUT}
                                                            ${FBVV_TEST_ENVIRONMENT})
endforeach()

# The MPI work queue (docs/validation.md "Across cores and machines"): the cheapest
# campaign tier (conical_ums smoke: two runs of about half a minute each) serially and
# under `mpirun -np 2`, metrics compared (tests/validation/mpi_queue_check.cmake). Open MPI
# refuses root without --allow-run-as-root, and more ranks than it counts cores without
# --oversubscribe: both are given, as CI runs as root on a 2-core machine; --bind-to none
# lets the kernel move a rank to the freer core of a shared machine.
# (The flags travel as one |-separated argument: a ; would split it.)
set(_mpi_flags ${MPIEXEC_PREFLAGS} --oversubscribe --allow-run-as-root --bind-to none)
string(REPLACE ";" "|" _mpi_flags "${_mpi_flags}")
add_test(NAME validation.mpi-queue
         COMMAND ${CMAKE_COMMAND} -DFBVV=$<TARGET_FILE:fbvv> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                 -DMPIEXEC_NUMPROC_FLAG=${MPIEXEC_NUMPROC_FLAG} "-DMPIEXEC_FLAGS=${_mpi_flags}"
                 -DCAMPAIGN=conical_ums -DTIER=smoke -DWORK=${CMAKE_BINARY_DIR}/results/mpi-queue
                 -P ${CMAKE_SOURCE_DIR}/tests/validation/mpi_queue_check.cmake)
set_tests_properties(validation.mpi-queue PROPERTIES LABELS validation TIMEOUT ${FBVV_CASE_TIMEOUT}
                                                      ${FBVV_TEST_ENVIRONMENT})
