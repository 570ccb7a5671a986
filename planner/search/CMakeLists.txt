# planner/search: the search algorithms over the discretised model, its
# successor generator, the packed state registry and the budgets.
add_library(pddl_planner_search
  successors.cc
  state_registry.cc
  search_space.cc
  search_engine.cc
  best_first.cc
  best_first_bound.cc
  anytime.cc
  bounded/bounded_pair.cc
  bounded/beam.cc
  hda_worker.cc
  owner_worker.cc
  hda_first_plan.cc
  hda.cc
  search.cc
)
target_include_directories(pddl_planner_search PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${XXHASH_INCLUDE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(pddl_planner_search PUBLIC pddl_planner_heuristics pddl_planner_analysis pddl_core_sim Threads::Threads)

# The same search over MPI processes (mpi/), for planner-mpi: only when
# CMake found MPI (the top-level CMakeLists.txt).
if(MPI_CXX_FOUND)
  add_subdirectory(mpi)
endif()
