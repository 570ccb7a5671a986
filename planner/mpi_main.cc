// planner-mpi DOMAIN PROBLEM: `planner` (the same options, main.cc) with
// its A* shared out over MPI processes by state hash
// (planner/search/mpi/mpi_search.h):
//
//   mpirun -np 4 planner-mpi DOMAIN PROBLEM --optimal
//
// Every rank runs the whole run alike; rank 0 alone prints the plan and
// statistics and writes the files; the job's exit code is rank 0's
// (docs/exit-codes.md). Built only when CMake finds MPI (mpi_absent.cc
// stands in for it otherwise).
#include <mpi.h>

#include <iostream>
#include <ostream>
#include <streambuf>
#include <string>

#include "core/load/cli_main.h"
#include "core/load/exit_codes.h"
#include "planner/cli_options.h"
#include "planner/run.h"
#include "planner/search/mpi/mpi_search.h"

namespace {

// Where the output of ranks other than 0 goes.
struct NullBuffer : std::streambuf {
  int overflow(int c) override { return c; }
};

// What planner-mpi cannot do ("" when the command line is fine).
std::string mpi_usage_error(const pddl::planner::RunOptions& o) {
  if (o.search.threads > 1) return "--threads: planner-mpi runs one search thread a rank; start more ranks instead";
  if (o.satisficing || o.search.bound >= 0) {
    return "planner-mpi runs A* (HDA* over MPI); it cannot go with --satisficing or --bound";
  }
  if (o.universal.wanted()) return "planner-mpi does not build or read universal plans; use planner";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  namespace mpi = pddl::planner::mpi;
  int provided = 0;
  // Only the main thread calls MPI (the run's watchdog thread never does).
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  const int rank = mpi::world_rank();
  NullBuffer null_buffer;
  std::ostream null_stream(&null_buffer);
  pddl::planner::CommandLine c;
  CLI::App app{"Cost-optimal PDDL+ planner on a time-discretised model, A* shared out over MPI ranks"};
  pddl::planner::add_options(app, c);
  int code = pddl::parse_and_run(app, argc, argv, "planner-mpi", c.limits, [&] {
    std::string why = pddl::planner::finish_options(app, c);
    if (why.empty()) why = mpi_usage_error(c.opt);
    if (!why.empty()) {
      if (rank == 0) std::cerr << "planner-mpi: " << why << '\n';
      return static_cast<int>(pddl::EXIT_USAGE);
    }
    c.opt.search.distributed = mpi::mpi_search;
    c.opt.search.ranks = mpi::world_size();
    if (rank != 0) {  // the same run, silent and writing nothing
      c.opt.quiet = true;
      c.opt.plan_out.clear();
      c.opt.json_out.clear();
      c.opt.report = false;
      return pddl::planner::run(c.opt, null_stream, null_stream);
    }
    return pddl::planner::run(c.opt, std::cout, std::cerr);
  });
  code = mpi::finish_run(code);
  MPI_Finalize();
  return code;
}
