# planner/: the discretised search over core's transition function; `planner`.
# Each folder is a library that may use only the ones before it, so that a
# heuristic cannot reach into the search and an analysis into neither
# (tests/layout checks the #includes as well):
#   analysis/    facts read off the grounded task once (task_facts.h)
#   heuristics/  estimates of the cost to go, one to a file, and their factory
#   search/      search algorithms, successors, the state registry, budgets
#   universal/   universal plans: the whole reachable space, cost to go, the table
#   output/      the plan for VAL, the report, statistics
#   run.cc       the whole flow behind `planner`, main.cc its command line
#                (cli_options.cc, shared with planner-mpi)
#   mpi_main.cc  `planner-mpi`: the same run with A* over MPI ranks (only
#                when CMake finds MPI; else mpi_absent.cc says so)
add_subdirectory(analysis)
add_subdirectory(heuristics)
add_subdirectory(search)
add_subdirectory(universal)
add_subdirectory(output)

add_library(pddl_planner run.cc)
target_include_directories(pddl_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_planner PUBLIC pddl_planner_output pddl_planner_universal pddl_planner_search pddl_core
  PRIVATE nlohmann_json::nlohmann_json)

add_executable(planner main.cc cli_options.cc)
target_link_libraries(planner PRIVATE pddl_planner CLI11::CLI11)

if(MPI_CXX_FOUND)
  add_executable(planner-mpi mpi_main.cc cli_options.cc)
  target_link_libraries(planner-mpi PRIVATE pddl_planner pddl_planner_search_mpi CLI11::CLI11)
else()
  add_executable(planner-mpi mpi_absent.cc)
  target_link_libraries(planner-mpi PRIVATE pddl_core)
endif()
