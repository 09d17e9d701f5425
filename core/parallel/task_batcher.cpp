#include "core/parallel/task_batcher.hpp"

#include <algorithm>

namespace raisc {

TaskBatcher::TaskBatcher(std::size_t clients, int threads, LoadReport* load)
    : active_(clients), threads_(threads), load_(load) {}

std::vector<std::string> TaskBatcher::map(std::size_t n, const TaskFunction& run) {
  Request req;
  req.n = n;
  req.run = &run;
  std::unique_lock<std::mutex> lock(m_);
  pending_.push_back(&req);
  if (pending_.size() == active_) run_round(lock);
  else cv_.wait(lock, [&] { return req.done; });
  if (req.error) std::rethrow_exception(req.error);
  return std::move(req.out);
}

void TaskBatcher::leave() {
  std::unique_lock<std::mutex> lock(m_);
  --active_;
  if (!pending_.empty() && pending_.size() == active_) run_round(lock);
}

void TaskBatcher::run_round(std::unique_lock<std::mutex>& lock) {
  std::vector<Request*> round;
  round.swap(pending_);
  lock.unlock();
  // The union in client order: task t of the round is task t - start[r] of request r.
  std::vector<std::size_t> start;
  std::size_t total = 0;
  for (const Request* r : round) start.push_back(total), total += r->n;
  std::vector<std::exception_ptr> errors(total);
  std::vector<std::string> bytes;
  std::exception_ptr pool_error;
  try {
    bytes = map_tasks(Ranks::self(), total, threads_, [&](std::size_t t) -> std::string {
      const auto r = static_cast<std::size_t>(std::upper_bound(start.begin(), start.end(), t) - start.begin()) - 1;
      try {
        return (*round[r]->run)(t - start[r]);
      } catch (...) {  // the client's own, rethrown to it alone
        errors[t] = std::current_exception();
        return {};
      }
    }, load_);
  } catch (...) {
    pool_error = std::current_exception();
  }
  for (std::size_t r = 0; r < round.size(); ++r) {
    Request& q = *round[r];
    q.error = pool_error;
    for (std::size_t i = 0; i < q.n && !q.error; ++i)
      if (errors[start[r] + i]) q.error = errors[start[r] + i];  // its lowest failing task, as map_tasks
    if (!q.error) q.out.assign(std::make_move_iterator(bytes.begin() + static_cast<long>(start[r])),
                               std::make_move_iterator(bytes.begin() + static_cast<long>(start[r] + q.n)));
  }
  lock.lock();
  for (Request* q : round) q->done = true;
  cv_.notify_all();
}

}  // namespace raisc
