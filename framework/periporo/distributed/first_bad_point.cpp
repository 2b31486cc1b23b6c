#include "periporo/distributed/first_bad_point.hpp"

#include "periporo/base/error.hpp"
#include "periporo/distributed/communicator.hpp"
#include "periporo/simulation/model.hpp"

namespace periporo {

BadPoint first_bad_point(const Model& m, Size local_first) {
  const Communicator& comm = Communicator::world();
  const Size none = static_cast<Size>(-1);
  const Size mine = local_first < m.point_count() ? static_cast<Size>(m.global_id(local_first)) : none;
  const Size lowest = comm.lowest(mine);
  BadPoint bad;
  bad.found = lowest != none;
  bad.here = bad.found && mine == lowest;
  bad.local = local_first;
  return bad;
}

void stop_every_rank(const std::string& message) {
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) throw RunError(message);
  const std::vector<char> text = comm.gather_bytes(std::vector<char>(message.begin(), message.end()));
  if (comm.rank() == 0) throw RunError(std::string(text.begin(), text.end()));
  throw RunError("stopped with every rank: rank 0 reports why");
}

void stop_every_rank_on_input_error(const std::function<void()>& work) {
  if (!Communicator::world().distributed()) return work();
  std::string problem;
  try {
    work();
  } catch (const InputError& e) {
    problem = e.what();
  }
  stop_every_rank_if_any(problem);
}

void agree_on_input_error(const std::function<void()>& work) {
  try {
    stop_every_rank_on_input_error(work);
  } catch (const RunError& e) {
    throw InputError(e.what());
  }
}

void stop_every_rank_if_any(const std::string& failure) {
  const Communicator& comm = Communicator::world();
  const Size none = static_cast<Size>(-1);
  const Size first = comm.lowest(failure.empty() ? none : static_cast<Size>(comm.rank()));
  if (first == none) return;
  stop_every_rank(first == static_cast<Size>(comm.rank()) ? failure : std::string());
}

}  // namespace periporo
