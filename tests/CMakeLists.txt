# GoogleTest suites, one folder per library, plus integration tests.
include(GoogleTest)

# pddl_add_test(NAME SOURCES... LIBS libs...)
function(pddl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PDDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDDL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "PDDL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# A test that loads the rover domain, with its engine-power library.
function(pddl_add_rover_test name)
  pddl_add_test(${name} ${ARGN})
  add_dependencies(${name} rover_power)
  target_compile_definitions(${name} PRIVATE ROVER_LIBRARY_DIR="$<TARGET_FILE_DIR:rover_power>")
endfunction()

find_program(PDDL_BASH bash REQUIRED)
foreach(dir parser core planner validator integration bad layout)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
