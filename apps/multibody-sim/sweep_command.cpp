#include "sweep_command.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include "exit_codes.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "progress_bar.hpp"
#include "sweep_dispatch.hpp"
#include "sweep_mpi.hpp"
#include "sweep_record.hpp"
#include "sweep_run.hpp"
#include "sweep_table.hpp"

namespace msim {

namespace {

std::string table_dir(const std::string& out) {
  const std::filesystem::path dir = std::filesystem::path(out).parent_path();
  return dir.empty() ? "." : dir.string();
}

// What can be known before any run: every path is in the model, and each
// value of each parameter (the others at their first) gives a valid model
// (for random samples: the interval's two ends). Combinations that fail
// only together are failed rows. The models are built on `threads`
// threads; the first failure in probe order is reported, as one thread would.
void check_before_running(const SweepRunner& runner, int threads) {
  const SweepSpec& spec = runner.spec();
  const std::vector<SweepValue> first = spec.values(0);
  const auto params = spec.parameters();
  struct Probe {
    std::vector<SweepValue> values;
    std::optional<hamilton::FieldLocation> where;  // none: run 0
    std::string what;
  };
  std::vector<Probe> probes;
  std::string run0;
  for (std::size_t i = 0; i < params.size(); ++i)
    run0 += (i ? ", " : "") + params[i]->path.text() + " = " + first[i].cell;
  probes.push_back({first, std::nullopt, run0});
  std::size_t offset = 0;
  for (const SweepAxis& axis : spec.axes) {
    std::vector<std::pair<std::vector<SweepValue>, hamilton::FieldLocation>> alternatives;
    if (axis.samples > 0) {
      for (const auto* ends : {&axis.low, &axis.high}) {
        std::vector<SweepValue> v;
        for (double x : *ends) v.push_back(number_value(x));
        alternatives.emplace_back(std::move(v), axis.parameters[0].where);
      }
    } else {
      for (std::size_t k = 1; k < axis.values.size(); ++k)
        alternatives.emplace_back(std::vector<SweepValue>{axis.values[k]}, axis.value_where[k]);
    }
    for (auto& [alternative, where] : alternatives) {
      Probe p{first, where, {}};
      for (std::size_t j = 0; j < alternative.size(); ++j) {
        p.values[offset + j] = alternative[j];
        p.what += (j ? ", " : "") + axis.parameters[j].path.text() + " = " + alternative[j].cell;
      }
      probes.push_back(std::move(p));
    }
    offset += axis.parameters.size();
  }

  std::vector<std::exception_ptr> failures(probes.size());
  std::atomic<std::size_t> next{0}, first_failure{probes.size()};
  auto work = [&] {
    for (std::size_t i; (i = next++) < probes.size() && i < first_failure;) {
      try {
        SweepRunner::Prepared p = runner.prepare(probes[i].values);
        SweepRecorder recorder(p.sim, spec.quantities);
      } catch (...) {
        failures[i] = std::current_exception();
        for (std::size_t f = first_failure; i < f && !first_failure.compare_exchange_weak(f, i);) {
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(probes.size())); ++t)
    pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (first_failure == probes.size()) return;
  const Probe& failed = probes[first_failure];
  try {
    std::rethrow_exception(failures[first_failure]);
  } catch (const SweepPathError&) {
    throw;
  } catch (const hamilton::ModelError& e) {
    if (!failed.where)
      throw hamilton::ModelError(spec.file + ": run 0 (" + failed.what +
                                 ") gives an invalid model: " + e.what());
    failed.where->fail(failed.what + " gives an invalid model: " + e.what());
  }
}

std::string duration_text(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

int exit_code_of(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const hamilton::ModelError&) {
    return kBadInput;
  } catch (const hamilton::OutputError&) {
    return kOutputError;
  } catch (...) {
    return kInternalError;
  }
}

// Ranks > 0: the sweep file read here too, rank 0's verdict on it, then runs.
int serve(const SweepArgs& args, const MpiSession& mpi) {
  std::optional<SweepSpec> spec;
  try {
    spec = read_sweep(args.file);
  } catch (const std::exception&) {
    // Rank 0 reads the same file and reports.
  }
  if (const int code = mpi.share_status(0)) return code;
  if (!spec) {
    std::fprintf(stderr, "multibody-sim sweep: rank %d cannot read %s, which rank 0 could\n",
                 mpi.rank(), args.file.c_str());
    mpi.abort(kBadInput);
  }
  const SweepRunner runner(*spec, table_dir(args.out));
  try {
    mpi.serve([&](long id) { return runner.run(id); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "multibody-sim sweep: rank %d: error: %s\n", mpi.rank(), e.what());
    mpi.abort(exit_code_of(std::current_exception()));
  }
  return kSuccess;
}

}  // namespace

int sweep_command(const SweepArgs& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!MpiSession::built_with_mpi() && MpiSession::launcher_size() > 1) {
    // Every rank would run the whole sweep: rank 0 alone does, on threads.
    if (MpiSession::launcher_rank() > 0) return kSuccess;
    std::fprintf(stderr,
                 "multibody-sim sweep: this multibody-sim was built without MPI: rank 0 runs "
                 "the whole sweep on its threads, the other %d ranks do nothing\n",
                 MpiSession::launcher_size() - 1);
  }
  // The loader's notes on each run's initial state would repeat per run.
  if (hamilton::logger()->level() == spdlog::level::info)
    hamilton::logger()->set_level(spdlog::level::warn);
  const MpiSession mpi;
  if (mpi.rank() > 0) return serve(args, mpi);

  int threads = args.threads > 0
                    ? args.threads
                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (mpi.active()) {
    if (args.threads > 1)
      std::fprintf(stderr,
                   "multibody-sim sweep: under MPI each process runs one run at a time; "
                   "--threads %d is ignored (start more processes)\n",
                   args.threads);
    threads = 1;
  }

  std::optional<SweepSpec> spec;
  std::optional<SweepRunner> runner;
  std::optional<SweepTable> table;
  try {
    const SweepTable::Existing existing = args.resume      ? SweepTable::Existing::Resume
                                          : args.overwrite ? SweepTable::Existing::Overwrite
                                                           : SweepTable::Existing::Refuse;
    SweepTable::refuse_existing(args.out, existing);
    spec = read_sweep(args.file);
    runner.emplace(*spec, table_dir(args.out));
    check_before_running(*runner, threads);
    if (!spec->trajectories.empty()) {
      const std::filesystem::path dir =
          std::filesystem::path(table_dir(args.out)) / spec->trajectories;
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec)
        throw hamilton::OutputError(dir.string() + ": cannot make the trajectory folder (" +
                                    ec.message() + ")");
    }
    table.emplace(args.out, runner->header(), existing, spec->run_count(),
                  [&](long id) { return runner->parameter_cells(id); });
  } catch (...) {
    mpi.share_status(exit_code_of(std::current_exception()));
    throw;
  }
  mpi.share_status(0);

  std::vector<long> todo;
  for (long id = 0; id < spec->run_count(); ++id)
    if (!table->has(id)) todo.push_back(id);
  threads = std::max(1, std::min<int>(threads, static_cast<int>(todo.size())));
  const int workers = threads + mpi.size() - 1;

  const auto progress = progress_bar_with_note(!args.quiet);
  const auto run_start = std::chrono::steady_clock::now();
  long done = 0, failed = 0;
  double load_seconds = 0.0, run_seconds = 0.0;
  const std::unique_ptr<RemoteWorkers> remote = mpi.remote_workers();
  try {
    dispatch(
        todo, threads, [&](long id) { return runner->run(id); }, remote.get(),
        [&](RunRow&& row) {
          table->append(row.id, row.line);
          ++done;
          failed += row.completed ? 0 : 1;
          load_seconds += row.load_seconds;
          run_seconds += row.run_seconds;
          if (progress) {
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
            const long left = static_cast<long>(todo.size()) - done;
            progress(double(done) / double(todo.size()),
                     std::to_string(done) + "/" + std::to_string(todo.size()) + " runs, " +
                         std::to_string(failed) + " failed, " +
                         duration_text(elapsed / double(done) * double(left)) + " left");
          }
        });
  } catch (...) {
    if (remote) {
      // The other ranks wait for runs that will not come: end them with this one.
      try {
        std::rethrow_exception(std::current_exception());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "multibody-sim sweep: error: %s\n", e.what());
      }
      mpi.abort(exit_code_of(std::current_exception()));
    }
    throw;
  }
  table->finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();

  if (!args.quiet) {
    std::printf("sweep       %s: %ld runs (%ld run now, %ld from the table), %ld failed\n",
                args.file.c_str(), spec->run_count(), done, table->resumed(), failed);
    std::printf("results     %s\n", args.out.c_str());
    std::printf("workers     %d (%s)\n", workers,
                mpi.active() ? (std::to_string(mpi.size()) + " MPI processes").c_str()
                             : (std::to_string(threads) + " threads").c_str());
    if (done > 0) {
      // What a run cost beyond its own load and stepping: the sweep's overhead.
      const double per_run = wall * workers / double(done);
      const double load = load_seconds / double(done), step = run_seconds / double(done);
      std::printf(
          "time        %.3g s wall (%.3g s total); per run %.3g ms model load, %.3g ms "
          "simulating, %.3g ms other (wall x workers / runs - both)\n",
          wall,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
          load * 1e3, step * 1e3, (per_run - load - step) * 1e3);
    }
  }
  return kSuccess;
}

}  // namespace msim
