#pragma once
// Hands the runs of a sweep to workers as they become free (dynamic
// scheduling: a long or failing run holds up only its own worker): threads
// of this process, and worker processes behind RemoteWorkers (MPI ranks).
// Finished rows come back to the calling thread, which alone writes the table.

#include <functional>
#include <optional>
#include <vector>

#include "sweep_run.hpp"

namespace msim {

class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  // Takes in what has arrived without waiting: each finished row goes to
  // `arrived`, and each worker that asks for work is given `next()` (an id,
  // or nullopt: stop). Returns whether anything arrived.
  virtual bool poll(const std::function<std::optional<long>()>& next,
                    const std::function<void(RunRow&&)>& arrived) = 0;
  // Every remote worker has been told to stop.
  virtual bool all_stopped() const = 0;
};

// Runs `todo` on `threads` threads here (each run on its own Simulation)
// and on `remote` (nullptr: none), calling `on_row` on this thread for each
// finished run in the order they finish. An exception (an OutputError from
// a run or from `on_row`) stops the handing out; it is rethrown once the
// threads here have stopped.
void dispatch(const std::vector<long>& todo, int threads, const std::function<RunRow(long)>& work,
              RemoteWorkers* remote, const std::function<void(RunRow&&)>& on_row);

}  // namespace msim
