#include "periporo/distributed/communicator.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>

#ifdef PERIPORO_WITH_MPI
#include <mpi.h>
#endif

namespace periporo {

namespace {
// Whether a launcher (mpirun, mpiexec, srun) started this process: Open MPI, MPICH and
// PMIx set these. A program started alone does not start MPI at all (it is one rank, and
// MPI's start-up costs time and hundreds of MB of address space).
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

// The number of processes the launcher started (1 when it does not say).
[[maybe_unused]] long launched_processes() {  // (used without MPI)
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::atol(v);
  return 1;
}
}  // namespace

#ifdef PERIPORO_WITH_MPI

namespace {
bool mpi_running() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}

// Counts and displacements of a gather of `mine` values from every rank.
std::vector<int> gathered_counts(int mine, int size, bool everywhere) {
  std::vector<int> counts(static_cast<std::size_t>(size));
  if (everywhere) MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  else MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  return counts;
}

std::vector<int> displacements(const std::vector<int>& counts) {
  std::vector<int> at(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) at[r] = at[r - 1] + counts[r - 1];
  return at;
}

// Every rank's values concatenated in rank order on rank 0 (empty elsewhere).
template <class T>
std::vector<T> gather_on_root(const std::vector<T>& mine, MPI_Datatype type, int size, int rank) {
  const std::vector<int> counts = gathered_counts(static_cast<int>(mine.size()), size, false);
  std::vector<T> all;
  std::vector<int> at;
  if (rank == 0) {
    at = displacements(counts);
    all.resize(static_cast<std::size_t>(at.back() + counts.back()));
  }
  MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), type, all.data(), counts.data(), at.data(), type, 0,
              MPI_COMM_WORLD);
  return all;
}

template <class T>
std::vector<std::vector<T>> exchange_with(const std::vector<int>& peers, const std::vector<std::vector<T>>& out,
                                          MPI_Datatype type) {
  const std::size_t n = peers.size();
  // Sizes first, then the values: a peer does not know how much it will receive.
  std::vector<unsigned long long> send_size(n), receive_size(n);
  std::vector<MPI_Request> requests(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    send_size[k] = out[k].size();
    MPI_Irecv(&receive_size[k], 1, MPI_UNSIGNED_LONG_LONG, peers[k], 1, MPI_COMM_WORLD, &requests[k]);
    MPI_Isend(&send_size[k], 1, MPI_UNSIGNED_LONG_LONG, peers[k], 1, MPI_COMM_WORLD, &requests[n + k]);
  }
  MPI_Waitall(static_cast<int>(2 * n), requests.data(), MPI_STATUSES_IGNORE);
  std::vector<std::vector<T>> in(n);
  for (std::size_t k = 0; k < n; ++k) {
    in[k].resize(receive_size[k]);
    MPI_Irecv(in[k].data(), static_cast<int>(receive_size[k]), type, peers[k], 2, MPI_COMM_WORLD, &requests[k]);
    MPI_Isend(out[k].data(), static_cast<int>(out[k].size()), type, peers[k], 2, MPI_COMM_WORLD,
              &requests[n + k]);
  }
  MPI_Waitall(static_cast<int>(2 * n), requests.data(), MPI_STATUSES_IGNORE);
  return in;
}
}  // namespace

Communicator::Communicator() {
  if (!mpi_running()) return;  // a program that never started MPI (the tests' default) is one rank
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

bool Communicator::built_with_mpi() { return true; }

double Communicator::min(double value) const {
  if (!distributed()) return value;
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return out;
}

double Communicator::max(double value) const {
  if (!distributed()) return value;
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

long long Communicator::sum(long long value) const {
  if (!distributed()) return value;
  long long out = value;
  MPI_Allreduce(&value, &out, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return out;
}

bool Communicator::any(bool value) const {
  if (!distributed()) return value;
  int mine = value ? 1 : 0, out = 0;
  MPI_Allreduce(&mine, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}

Size Communicator::lowest(Size value) const {
  if (!distributed()) return value;
  unsigned long long mine = value, out = value;
  MPI_Allreduce(&mine, &out, 1, MPI_UNSIGNED_LONG_LONG, MPI_MIN, MPI_COMM_WORLD);
  return static_cast<Size>(out);
}

std::vector<double> Communicator::all_gather(const std::vector<double>& mine) const {
  if (!distributed()) return mine;
  const std::vector<int> counts = gathered_counts(static_cast<int>(mine.size()), size_, true);
  const std::vector<int> at = displacements(counts);
  std::vector<double> all(static_cast<std::size_t>(at.back() + counts.back()));
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(), at.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

std::vector<double> Communicator::gather(const std::vector<double>& mine) const {
  return distributed() ? gather_on_root(mine, MPI_DOUBLE, size_, rank_) : mine;
}

std::vector<char> Communicator::gather_bytes(const std::vector<char>& mine) const {
  return distributed() ? gather_on_root(mine, MPI_CHAR, size_, rank_) : mine;
}

void Communicator::broadcast(std::vector<double>& values) const {
  if (!distributed()) return;
  unsigned long long n = values.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  values.resize(n);
  MPI_Bcast(values.data(), static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

std::vector<std::vector<double>> Communicator::exchange(const std::vector<int>& peers,
                                                        const std::vector<std::vector<double>>& out) const {
  for (const auto& o : out) sent_bytes_ += sizeof(unsigned long long) + o.size() * sizeof(double);
  return exchange_with(peers, out, MPI_DOUBLE);
}

std::vector<std::vector<Index>> Communicator::exchange(const std::vector<int>& peers,
                                                       const std::vector<std::vector<Index>>& out) const {
  static_assert(sizeof(Index) == sizeof(unsigned));
  for (const auto& o : out) sent_bytes_ += sizeof(unsigned long long) + o.size() * sizeof(Index);
  return exchange_with(peers, out, MPI_UNSIGNED);
}

void Communicator::barrier() const {
  if (distributed()) MPI_Barrier(MPI_COMM_WORLD);
}

void Communicator::abort(int code) const {
  if (distributed()) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

DistributedRuntime::DistributedRuntime(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
  // Threads: TBB runs inside a rank, and only the main thread calls MPI (funneled).
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
}

DistributedRuntime::~DistributedRuntime() {
  if (mpi_running()) MPI_Finalize();
}

#else  // one process

Communicator::Communicator() = default;
bool Communicator::built_with_mpi() { return false; }
double Communicator::min(double value) const { return value; }
double Communicator::max(double value) const { return value; }
long long Communicator::sum(long long value) const { return value; }
bool Communicator::any(bool value) const { return value; }
Size Communicator::lowest(Size value) const { return value; }
std::vector<double> Communicator::all_gather(const std::vector<double>& mine) const { return mine; }
std::vector<double> Communicator::gather(const std::vector<double>& mine) const { return mine; }
std::vector<char> Communicator::gather_bytes(const std::vector<char>& mine) const { return mine; }
void Communicator::broadcast(std::vector<double>&) const {}
std::vector<std::vector<double>> Communicator::exchange(const std::vector<int>& peers,
                                                        const std::vector<std::vector<double>>&) const {
  return std::vector<std::vector<double>>(peers.size());
}
std::vector<std::vector<Index>> Communicator::exchange(const std::vector<int>& peers,
                                                       const std::vector<std::vector<Index>>&) const {
  return std::vector<std::vector<Index>>(peers.size());
}
void Communicator::barrier() const {}
void Communicator::abort(int code) const { std::exit(code); }
// Started by mpirun on several processes, a build without MPI would run the whole scene
// once per process, into the same folder: refused.
DistributedRuntime::DistributedRuntime(int*, char***) {
  if (!launched_by_mpi() || launched_processes() <= 1) return;
  std::fputs("periporo: error: this periporo was built without MPI (PERIPORO_MPI=off, or MPI not found at build "
             "time): under mpirun each of the processes would run the whole scene. Rebuild with MPI "
             "(docs/parallel.md) or run one process.\n",
             stderr);
  std::exit(2);
}
DistributedRuntime::~DistributedRuntime() = default;

#endif

Communicator& Communicator::world() {
  static Communicator c;
  return c;
}

}  // namespace periporo
