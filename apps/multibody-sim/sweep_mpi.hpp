#pragma once
// A sweep across processes with MPI: rank 0 hands out run ids one at a
// time to whichever rank asks (with its finished row), writes the table and
// runs one run at a time itself; every other rank asks, runs, sends its row
// back. MPI is optional at build time (HAMILTON_HAVE_MPI); it is started
// only when the process was launched by mpirun or srun, so a plain
// `multibody-sim sweep` never touches it.

#include <functional>
#include <memory>

#include "sweep_dispatch.hpp"

namespace msim {

class MpiSession {
 public:
  // Starts MPI when launched by an MPI launcher; otherwise rank 0 of 1.
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // This multibody-sim was built with MPI.
  static bool built_with_mpi();
  // The environment of an MPI launcher (OMPI_COMM_WORLD_SIZE, PMI_SIZE, ...):
  // its size and this process's rank, or 1 and 0.
  static int launcher_size();
  static int launcher_rank();

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Rank 0's `code` on every rank: 0 to go on, else the exit code all leave with.
  int share_status(int code) const;
  // Ends every rank at once (after a failure rank 0 cannot recover from in order).
  [[noreturn]] void abort(int code) const;
  // Rank 0: the other ranks as RemoteWorkers.
  std::unique_ptr<RemoteWorkers> remote_workers() const;
  // Ranks > 0: ask rank 0 for runs and send back their rows until told to stop.
  void serve(const std::function<RunRow(long)>& work) const;

 private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace msim
