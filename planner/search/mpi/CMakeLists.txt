# planner/search/mpi: hash-distributed A* across MPI processes (mpi_search.h),
# built only when CMake finds MPI; planner-mpi links it, planner never does.
add_library(pddl_planner_search_mpi
  mpi_wire.cc
  mpi_worker.cc
  mpi_search.cc
)
target_include_directories(pddl_planner_search_mpi PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_planner_search_mpi PUBLIC pddl_planner_search MPI::MPI_CXX)
# Only MPI's C interface is used: Open MPI's deprecated C++ bindings warn
# under -Wextra (and so fail -Werror).
target_compile_definitions(pddl_planner_search_mpi PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
