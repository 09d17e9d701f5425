#pragma once
// The processes of one run: MPI_COMM_WORLD when raisc is built with MPI
// (RAISC_WITH_MPI, optional) and launched by mpirun / srun, else this
// process alone. Every rank runs the same program on the same input
// (SPMD); collective calls are made by every rank in the same order.
//
// All MPI calls go through one lock (MPI_THREAD_SERIALIZED), so the OpenMP
// threads of a rank may each talk to the root. Waiting never spins a core
// for long: a pending request is tested, then the thread sleeps briefly
// (Backoff), so a rank with nothing to do leaves the machine to the ranks
// that work.
#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace raisc {

class Ranks {
 public:
  /// The world of this run: size 1 until a ParallelSession starts MPI.
  static const Ranks& world();
  /// This process alone (size 1), whatever the world is.
  static const Ranks& self();
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  bool distributed() const { return size_ > 1; }

  // Collective (every rank, same order; nothing to do for one rank).
  void barrier() const;
  /// The root's bytes on every rank.
  void broadcast(std::string& bytes) const;
  /// The root's flag on every rank.
  bool broadcast_flag(bool root_value) const;

  // Point to point (core/parallel/task_pool.cpp). Throw std::logic_error
  // without MPI.
  void send(int to, int tag, const std::string& bytes) const;
  /// A message with this tag from `from` (-1: any rank), or false at once
  /// when none has arrived.
  bool try_receive(int from, int tag, int& sender, std::string& bytes) const;
  /// Waits (politely) for a message with this tag from `from`.
  std::string receive(int from, int tag) const;
  /// Starts sending; the bytes must stay alive until send_done() is true.
  struct Pending;
  Pending* send_later(int to, int tag, std::string bytes) const;
  /// true (and `p` freed) once the send has completed.
  bool send_done(Pending* p) const;

  /// The run's counter, a 64-bit integer in the root's memory that every
  /// thread of every rank adds to without the root's CPU (MPI one-sided
  /// fetch-and-add on a window made when MPI starts). Several ranks only
  /// (std::logic_error otherwise: one process counts with an atomic).
  std::int64_t counter_fetch_add(std::int64_t d) const;
  /// Sets it (atomically with respect to counter_fetch_add).
  void counter_store(std::int64_t v) const;

 private:
  friend class ParallelSession;
  int rank_ = 0;
  int size_ = 1;
};

struct ParallelLaunchError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// After a ParallelLaunchError, once the root has reported it: every rank
/// meets the others and ends MPI, so no rank exits (and has the launcher
/// abort the job) before the root's message is out. Nothing without MPI.
void finish_failed_launch();

/// Starts MPI for the life of the program (main), or, in a build without
/// MPI, checks that no launcher started several copies of this process.
class ParallelSession {
 public:
  /// Throws ParallelLaunchError when the launch cannot work; MPI is then
  /// still running, for the caller to report on the root and then call
  /// finish_failed_launch().
  ParallelSession(int& argc, char**& argv);
  ~ParallelSession();
  ParallelSession(const ParallelSession&) = delete;
  ParallelSession& operator=(const ParallelSession&) = delete;
};

/// The number of ranks a launcher (Open MPI's mpirun, a PMI launcher such
/// as srun or MPICH's hydra) says this process is one of; 1 when none did.
/// `env` reads an environment variable (nullptr: unset).
int launcher_ranks(const std::function<const char*(const char*)>& env);

/// Marks the start of collective work: from here on, an error on one rank
/// cannot be recovered from by the others (they would wait for it), so
/// end_run_after_error() stops every rank.
void begin_collective_work();
bool collective_work_begun();
/// Ends the program after an error already printed: exit(code) alone, or
/// MPI_Abort(code) for every rank once collective work has begun on several.
[[noreturn]] void end_run_after_error(int code);

/// Waits a little while for another rank (test again at once, then sleep).
class Backoff {
 public:
  /// Tests again at once for `spin`, then sleeps `nap` at a time, and
  /// `sleep` at a time after 2 ms.
  explicit Backoff(std::chrono::microseconds spin = std::chrono::microseconds(200),
                   std::chrono::microseconds nap = std::chrono::microseconds(10),
                   std::chrono::microseconds sleep = std::chrono::microseconds(100))
      : spin_(spin), nap_(nap), sleep_(sleep) {}
  void pause();

 private:
  std::chrono::microseconds spin_, nap_, sleep_;
  int tries_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace raisc
