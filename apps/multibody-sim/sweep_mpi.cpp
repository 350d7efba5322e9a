#include "sweep_mpi.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#ifdef HAMILTON_HAVE_MPI
// The C API only: Open MPI's and MPICH's deprecated C++ bindings would need
// their C++ library too.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace msim {

namespace {

int env_int(const char* const* names, int fallback) {
  for (const char* const* n = names; *n; ++n)
    if (const char* v = std::getenv(*n)) return std::atoi(v);
  return fallback;
}

// OpenMPI's mpirun, then PMIx/PMI (srun, MPICH's hydra).
constexpr const char* kSizeVars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", nullptr};
constexpr const char* kRankVars[] = {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", nullptr};

[[maybe_unused]] bool launched() {
  for (const char* const* n = kSizeVars; *n; ++n)
    if (std::getenv(*n)) return true;
  return false;
}

#ifdef HAMILTON_HAVE_MPI
// Waits for `request` sleeping between tests: Open MPI's blocking calls
// poll at full speed, which would take a core from the runs (a rank waiting
// for rank 0's checks, or at the end for the last runs of the others).
void wait(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

constexpr int kRowTag = 1;     // worker -> 0: a finished row, or "" (asking for the first run)
constexpr int kAssignTag = 2;  // 0 -> worker: a run id, or -1: stop

// A row on the wire: "id completed load_seconds run_seconds\nline".
std::string encode(const RunRow& r) {
  char head[128];
  std::snprintf(head, sizeof head, "%ld %d %.17g %.17g\n", r.id, r.completed ? 1 : 0,
                r.load_seconds, r.run_seconds);
  return head + r.line;
}

RunRow decode(const std::string& s) {
  RunRow r;
  int completed = 0;
  std::sscanf(s.c_str(), "%ld %d %lg %lg", &r.id, &completed, &r.load_seconds, &r.run_seconds);
  r.completed = completed != 0;
  r.line = s.substr(s.find('\n') + 1);
  return r;
}

class MpiWorkers final : public RemoteWorkers {
 public:
  explicit MpiWorkers(int size) : remaining_(size - 1) {}
  bool poll(const std::function<std::optional<long>()>& next,
            const std::function<void(RunRow&&)>& arrived) override {
    bool any = false;
    while (remaining_ > 0) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kRowTag, MPI_COMM_WORLD, &flag, &status);
      if (!flag) break;
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      std::string msg(static_cast<std::size_t>(count), '\0');
      MPI_Recv(msg.data(), count, MPI_CHAR, status.MPI_SOURCE, kRowTag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      // Answer first: the worker starts its next run while this one writes.
      const std::optional<long> id = next();
      const long long assign = id ? *id : -1;
      MPI_Send(&assign, 1, MPI_LONG_LONG, status.MPI_SOURCE, kAssignTag, MPI_COMM_WORLD);
      if (!id) --remaining_;
      if (!msg.empty()) arrived(decode(msg));
      any = true;
    }
    return any;
  }
  bool all_stopped() const override { return remaining_ == 0; }

 private:
  int remaining_;  // workers not yet told to stop
};
#endif

}  // namespace

bool MpiSession::built_with_mpi() {
#ifdef HAMILTON_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int MpiSession::launcher_size() { return env_int(kSizeVars, 1); }
int MpiSession::launcher_rank() { return env_int(kRankVars, 0); }

MpiSession::MpiSession() {
#ifdef HAMILTON_HAVE_MPI
  if (!launched()) return;
  // Only this (the main) thread calls MPI; the worker threads do not.
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

MpiSession::~MpiSession() {
#ifdef HAMILTON_HAVE_MPI
  if (!active_) return;
  MPI_Request all_here;  // MPI_Finalize's own wait for the others would poll at full speed
  MPI_Ibarrier(MPI_COMM_WORLD, &all_here);
  wait(all_here);
  MPI_Finalize();
#endif
}

int MpiSession::share_status(int code) const {
#ifdef HAMILTON_HAVE_MPI
  if (active_) {
    MPI_Request shared;
    MPI_Ibcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD, &shared);
    wait(shared);
  }
#endif
  return code;
}

void MpiSession::abort(int code) const {
#ifdef HAMILTON_HAVE_MPI
  if (active_) {
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, code);
  }
#endif
  std::exit(code);
}

std::unique_ptr<RemoteWorkers> MpiSession::remote_workers() const {
#ifdef HAMILTON_HAVE_MPI
  if (active_ && size_ > 1) return std::make_unique<MpiWorkers>(size_);
#endif
  return nullptr;
}

void MpiSession::serve(const std::function<RunRow(long)>& work) const {
#ifdef HAMILTON_HAVE_MPI
  std::string msg;  // empty: the first request
  while (true) {
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kRowTag, MPI_COMM_WORLD);
    long long id = -1;
    MPI_Request assigned;
    MPI_Irecv(&id, 1, MPI_LONG_LONG, 0, kAssignTag, MPI_COMM_WORLD, &assigned);
    wait(assigned);
    if (id < 0) return;
    msg = encode(work(static_cast<long>(id)));
  }
#else
  (void)work;
#endif
}

}  // namespace msim
