# Integration tests: the planner and validator executables end to end, driven
# by integration.sh (one ctest test per check; see the script's header).
find_program(PDDL_BASH bash REQUIRED)
find_program(PDDL_JQ jq)

set(integration_script ${CMAKE_CURRENT_SOURCE_DIR}/integration.sh)
set(integration_work ${CMAKE_CURRENT_BINARY_DIR}/work)

function(pddl_add_integration_test check)
  add_test(NAME integration_${check}
    COMMAND ${PDDL_BASH} ${integration_script} $<TARGET_FILE:planner> $<TARGET_FILE:validate>
            ${PROJECT_SOURCE_DIR} ${integration_work}/${check} ${check})
  set_tests_properties(integration_${check} PROPERTIES TIMEOUT 90 LABELS integration)
endfunction()

# Reads the planner's --json with jq (scripts/install-deps.sh installs it).
# Registered even without jq, so that a missing jq fails loudly instead of
# the check quietly disappearing.
if(NOT PDDL_JQ)
  message(WARNING "jq not found: integration_tank will fail (apt-get install jq)")
endif()
pddl_add_integration_test(tank)
pddl_add_integration_test(parse)
# One test per row of problems/known-answers.tsv checked by `test` (each a
# few seconds in a Release build; the small-battery row exhausts 191k states).
file(STRINGS ${PROJECT_SOURCE_DIR}/problems/known-answers.tsv known_rows REGEX "^[^#].*\ttest$")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/problems/known-answers.tsv)
foreach(row IN LISTS known_rows)
  string(REGEX MATCH "^[^\t]+" problem "${row}")
  string(REGEX REPLACE "\\.pddl$" "" name "${problem}")
  add_test(NAME integration_known_${name}
    COMMAND ${PDDL_BASH} ${integration_script} $<TARGET_FILE:planner> $<TARGET_FILE:validate>
            ${PROJECT_SOURCE_DIR} ${integration_work}/known_${name} known:${problem})
  set_tests_properties(integration_known_${name} PROPERTIES TIMEOUT 120 LABELS integration)
endforeach()
if(NOT known_rows)
  message(FATAL_ERROR "no test rows read from problems/known-answers.tsv")
endif()

# The tools as processes: limits over the whole run, signals, stdout.
pddl_add_test(integration_limits_test SOURCES limits_test.cc LIBS)
add_dependencies(integration_limits_test planner validate rover_power)
target_compile_definitions(integration_limits_test PRIVATE
  PLANNER_EXE="$<TARGET_FILE:planner>" VALIDATE_EXE="$<TARGET_FILE:validate>")

# planner-mpi under mpirun (mpi_test.cc): registered with or without MPI, so
# that a build without it shows the tests as skipped, with the reason.
if(MPI_CXX_FOUND)
  set(pddl_have_mpi 1)
  set(pddl_mpirun "${MPIEXEC_EXECUTABLE}")
else()
  set(pddl_have_mpi 0)
  set(pddl_mpirun "")
endif()
pddl_add_rover_test(integration_mpi_test SOURCES mpi_test.cc LIBS nlohmann_json::nlohmann_json)
target_include_directories(integration_mpi_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(integration_mpi_test planner planner-mpi validate)
target_compile_definitions(integration_mpi_test PRIVATE
  PLANNER_EXE="$<TARGET_FILE:planner>" PLANNER_MPI_EXE="$<TARGET_FILE:planner-mpi>"
  VALIDATE_EXE="$<TARGET_FILE:validate>" MPIRUN_EXE="${pddl_mpirun}" HAVE_MPI=${pddl_have_mpi})
