#include "core/parallel/ranks.hpp"

#include <chrono>
#include <climits>
#include <cstdlib>
#include <mutex>
#include <thread>

#include <sys/prctl.h>

#ifdef RAISC_WITH_MPI
#include <mpi.h>

#include "core/io/content_hash.hpp"
#include "core/io/run_environment.hpp"  // the ranks' math libraries, compared at launch
#endif

namespace raisc {
namespace {

Ranks& mutable_world() {
  static Ranks w;
  return w;
}
bool collective_started = false;

#ifdef RAISC_WITH_MPI
std::mutex mpi_lock;  // MPI_THREAD_SERIALIZED: one MPI call at a time
bool mpi_started = false;
MPI_Win counter_window = MPI_WIN_NULL;  // the root's 64-bit counter

/// Tests the request until it completes, without holding the lock between tests.
void wait_for(MPI_Request& r) {
  Backoff b;
  for (;;) {
    int done = 0;
    {
      std::lock_guard<std::mutex> g(mpi_lock);
      MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    }
    if (done) return;
    b.pause();
  }
}
constexpr std::size_t kChunk = std::size_t(1) << 30;  // MPI counts are int

/// A message's length as MPI's int count.
int message_count(const std::string& bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("raisc: a result of " + std::to_string(bytes.size()) +
                             " bytes is too large for one MPI message (2 GiB)");
  return static_cast<int>(bytes.size());
}
#endif

int positive_int(const char* v) {
  if (!v || !*v) return 0;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return (*end == '\0' && n > 0 && n <= INT_MAX) ? static_cast<int>(n) : 0;
}

}  // namespace

const Ranks& Ranks::world() { return mutable_world(); }
const Ranks& Ranks::self() {
  static const Ranks alone;
  return alone;
}

void Backoff::pause() {
  // A reply usually takes a few microseconds: test again at once for a
  // while (spin_), then sleep in short steps (nap_; timer slack 1 us, or
  // Linux rounds a 10 us sleep up to 60), and after 2 ms in longer ones
  // (sleep_), so an idle rank costs next to nothing. Never sched_yield:
  // when a rank's threads share a core, a yield hands the one computing a
  // whole time slice (measured with an earlier hand-out: 3.8 ms per task).
  using namespace std::chrono;
  if (tries_++ == 0) start_ = steady_clock::now();
  const auto waited = steady_clock::now() - start_;
  if (waited < spin_) return;
  thread_local bool slack_set = false;
  if (!slack_set) {
    prctl(PR_SET_TIMERSLACK, 1000UL, 0, 0, 0);  // this thread's sleeps: +1 us, not +50 us
    slack_set = true;
  }
  std::this_thread::sleep_for(waited < milliseconds(2) ? nap_ : sleep_);
}

int launcher_ranks(const std::function<const char*(const char*)>& env) {
  for (const char* key : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (int n = positive_int(env(key)); n > 0) return n;
  return 1;
}

void begin_collective_work() { collective_started = true; }
bool collective_work_begun() { return collective_started; }

void end_run_after_error(int code) {
#ifdef RAISC_WITH_MPI
  if (mpi_started && Ranks::world().distributed() && collective_started) MPI_Abort(MPI_COMM_WORLD, code);
  if (mpi_started) MPI_Finalize();
#endif
  std::exit(code);
}

ParallelSession::ParallelSession(int& argc, char**& argv) {
#ifdef RAISC_WITH_MPI
  // Started only under a launcher: a plain `raisc ...` stays a plain process
  // (MPI_Init would otherwise start a singleton runtime for nothing).
  if (launcher_ranks([](const char* k) { return std::getenv(k); }) <= 1 && !std::getenv("RAISC_MPI")) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  mpi_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &mutable_world().rank_);  // so that only the root reports an error below
  MPI_Comm_size(MPI_COMM_WORLD, &mutable_world().size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    throw ParallelLaunchError("this MPI library does not offer MPI_THREAD_SERIALIZED (it offers level " +
                              std::to_string(provided) + "); raisc's threads need it");
  }
  // Every rank's C math library must give the root's bits (another CPU's
  // variants of exp, sin, ... would make a task's result depend on the rank
  // that ran it): the lowest rank whose identity differs, or size.
  {
    Fnv1a mine;
    mine.update(math_library_identity());
    std::uint64_t root = mine.value();
    MPI_Bcast(&root, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    const int me = mutable_world().rank_, n = mutable_world().size_;
    int odd = root == mine.value() ? n : me, first = n;
    MPI_Allreduce(&odd, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (first < n) {
      throw ParallelLaunchError(
          "MPI rank " + std::to_string(first) + "'s C math library is not rank 0's (another version, or other bits on its CPU; " +
          (me == first ? "this rank: " + math_library_identity() : "rank 0: " + math_library_identity()) +
          "): a task's results would depend on the rank that ran it. Run every rank on one kind of CPU, or give "
          "every rank glibc's SSE2 variants (GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4 on each; docs/hardening.md)");
    }
  }
  // The counter: 8 bytes on the root, one passive-target epoch for the
  // whole run (lock_all now, unlock_all at the end).
  void* base = nullptr;
  MPI_Win_allocate(mutable_world().rank_ == 0 ? sizeof(std::int64_t) : 0, sizeof(std::int64_t), MPI_INFO_NULL,
                   MPI_COMM_WORLD, &base, &counter_window);
  if (mutable_world().rank_ == 0) *static_cast<std::int64_t*>(base) = 0;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win_lock_all(MPI_MODE_NOCHECK, counter_window);
#else
  (void)argc;
  (void)argv;
  const int n = launcher_ranks([](const char* k) { return std::getenv(k); });
  if (n > 1)
    throw ParallelLaunchError("launched as one of " + std::to_string(n) +
                              " MPI ranks, but this raisc was built without MPI: each rank would run the whole job "
                              "alone and write the same files. Install libopenmpi-dev and rebuild (scripts/setup.sh "
                              "finds it), or run raisc without mpirun");
#endif
}

void finish_failed_launch() {
#ifdef RAISC_WITH_MPI
  if (!mpi_started) return;
  // Every rank waits here until the root has reported the error, then all
  // finalize: a rank that exited with its error first would have the
  // launcher abort the job, and the root killed before its message
  // (mpi_math-library caught this under load).
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  mpi_started = false;
#endif
}

ParallelSession::~ParallelSession() {
#ifdef RAISC_WITH_MPI
  if (mpi_started) {
    if (counter_window != MPI_WIN_NULL) {
      MPI_Win_unlock_all(counter_window);
      MPI_Win_free(&counter_window);
    }
    MPI_Finalize();
    mpi_started = false;
  }
#endif
}

void Ranks::barrier() const {
  if (!distributed()) return;
#ifdef RAISC_WITH_MPI
  MPI_Request r;
  {
    std::lock_guard<std::mutex> g(mpi_lock);
    MPI_Ibarrier(MPI_COMM_WORLD, &r);
  }
  wait_for(r);
#endif
}

void Ranks::broadcast(std::string& bytes) const {
  (void)bytes;
  if (!distributed()) return;
#ifdef RAISC_WITH_MPI
  unsigned long long n = bytes.size();
  MPI_Request r;
  {
    std::lock_guard<std::mutex> g(mpi_lock);
    MPI_Ibcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD, &r);
  }
  wait_for(r);
  bytes.resize(n);
  for (std::size_t at = 0; at < n; at += kChunk) {
    const int len = static_cast<int>(std::min<std::size_t>(kChunk, n - at));
    {
      std::lock_guard<std::mutex> g(mpi_lock);
      MPI_Ibcast(bytes.data() + at, len, MPI_BYTE, 0, MPI_COMM_WORLD, &r);
    }
    wait_for(r);
  }
#endif
}

bool Ranks::broadcast_flag(bool root_value) const {
  std::string b(1, root_value ? '1' : '0');
  broadcast(b);
  return b == "1";
}

void Ranks::send(int to, int tag, const std::string& bytes) const {
#ifdef RAISC_WITH_MPI
  const int count = message_count(bytes);
  MPI_Request r;
  {
    std::lock_guard<std::mutex> g(mpi_lock);
    MPI_Isend(bytes.data(), count, MPI_BYTE, to, tag, MPI_COMM_WORLD, &r);
  }
  wait_for(r);
#else
  (void)to, (void)tag, (void)bytes;
  throw std::logic_error("Ranks::send without MPI");
#endif
}

bool Ranks::try_receive(int from, int tag, int& sender, std::string& bytes) const {
#ifdef RAISC_WITH_MPI
  std::lock_guard<std::mutex> g(mpi_lock);
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, tag, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&st, MPI_BYTE, &count);
  bytes.resize(static_cast<std::size_t>(count));
  // The message is matched by its source and tag, and MPI keeps the order
  // of messages between two ranks: this receive takes the probed one.
  MPI_Recv(bytes.data(), count, MPI_BYTE, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  sender = st.MPI_SOURCE;
  return true;
#else
  (void)from, (void)tag, (void)sender, (void)bytes;
  throw std::logic_error("Ranks::try_receive without MPI");
#endif
}

struct Ranks::Pending {
  std::string bytes;
#ifdef RAISC_WITH_MPI
  MPI_Request request;
#endif
};

Ranks::Pending* Ranks::send_later(int to, int tag, std::string bytes) const {
#ifdef RAISC_WITH_MPI
  const int count = message_count(bytes);
  auto* p = new Pending{std::move(bytes), MPI_REQUEST_NULL};
  std::lock_guard<std::mutex> g(mpi_lock);
  MPI_Isend(p->bytes.data(), count, MPI_BYTE, to, tag, MPI_COMM_WORLD, &p->request);
  return p;
#else
  (void)to, (void)tag, (void)bytes;
  throw std::logic_error("Ranks::send_later without MPI");
#endif
}

bool Ranks::send_done(Pending* p) const {
#ifdef RAISC_WITH_MPI
  int done = 0;
  {
    std::lock_guard<std::mutex> g(mpi_lock);
    MPI_Test(&p->request, &done, MPI_STATUS_IGNORE);
  }
  if (done) delete p;
  return done != 0;
#else
  (void)p;
  return true;
#endif
}

std::int64_t Ranks::counter_fetch_add(std::int64_t d) const {
#ifdef RAISC_WITH_MPI
  if (distributed()) {
    std::int64_t old = 0;
    std::lock_guard<std::mutex> g(mpi_lock);
    MPI_Fetch_and_op(&d, &old, MPI_INT64_T, 0, 0, MPI_SUM, counter_window);
    MPI_Win_flush(0, counter_window);
    return old;
  }
#endif
  (void)d;
  throw std::logic_error("Ranks::counter_fetch_add on one process");
}

void Ranks::counter_store(std::int64_t v) const {
#ifdef RAISC_WITH_MPI
  if (distributed()) {
    std::lock_guard<std::mutex> g(mpi_lock);
    MPI_Accumulate(&v, 1, MPI_INT64_T, 0, 0, 1, MPI_INT64_T, MPI_REPLACE, counter_window);
    MPI_Win_flush(0, counter_window);
    return;
  }
#endif
  (void)v;
  throw std::logic_error("Ranks::counter_store on one process");
}

std::string Ranks::receive(int from, int tag) const {
  Backoff b;
  std::string bytes;
  int sender = 0;
  while (!try_receive(from, tag, sender, bytes)) b.pause();
  return bytes;
}

}  // namespace raisc
