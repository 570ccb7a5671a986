# Bad inputs with their exact expected messages and exit codes, all run by
# one test (tests/bad/run.sh; a new case is one folder under cases/).
add_test(NAME bad_inputs
  COMMAND ${PDDL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:planner> $<TARGET_FILE:validate>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(bad_inputs PROPERTIES TIMEOUT 900)
