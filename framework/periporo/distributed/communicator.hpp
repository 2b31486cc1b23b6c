// The processes of a distributed run (docs/parallel.md). A thin layer over MPI that
// keeps <mpi.h> out of every other file: without MPI at build time, or on one rank, it
// is a communicator of one process and every operation is the identity.
//
// Every operation here is collective unless it says otherwise: all ranks call it, in the
// same order. Results do not depend on timing: gathers are in rank order, so that a sum
// formed from them is the same on every rank and for every number of ranks
// (distributed/reproducible_sum.hpp).
#pragma once

#include <string>
#include <vector>

#include "periporo/base/types.hpp"

namespace periporo {

class Communicator {
 public:
  // The processes started together (MPI_COMM_WORLD); one process without MPI.
  static Communicator& world();
  // Whether this build can run on several processes.
  static bool built_with_mpi();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  double min(double value) const;
  double max(double value) const;
  long long sum(long long value) const;  // integers: exact in any order
  bool any(bool value) const;
  // The lowest of the values (Size(-1) stands for none): the first bad point by global id.
  Size lowest(Size value) const;

  // Every rank's vector, concatenated in rank order, on every rank.
  std::vector<double> all_gather(const std::vector<double>& mine) const;
  // The same, on rank 0 only (the others get an empty vector).
  std::vector<double> gather(const std::vector<double>& mine) const;
  std::vector<char> gather_bytes(const std::vector<char>& mine) const;
  void broadcast(std::vector<double>& values) const;  // from rank 0

  // Point to point with a fixed set of peers: sends outgoing[k] to peers[k] and returns
  // what each peer sent back, in the same order. Both sides must name each other.
  std::vector<std::vector<double>> exchange(const std::vector<int>& peers,
                                            const std::vector<std::vector<double>>& outgoing) const;
  std::vector<std::vector<Index>> exchange(const std::vector<int>& peers,
                                           const std::vector<std::vector<Index>>& outgoing) const;

  void barrier() const;
  // Bytes this rank has sent so far by `exchange` (the halo and contact messages, sizes
  // included; collectives not counted). Not collective.
  unsigned long long sent_bytes() const { return sent_bytes_; }
  // Ends every process at once (a rank that cannot go on and cannot tell the others).
  [[noreturn]] void abort(int code) const;

 private:
  Communicator();
  int rank_ = 0;
  int size_ = 1;
  mutable unsigned long long sent_bytes_ = 0;
};

// Starts MPI for the life of the program when it was built with it (periporo's main
// calls it first, with its arguments); without MPI it does nothing.
class DistributedRuntime {
 public:
  DistributedRuntime(int* argc, char*** argv);
  ~DistributedRuntime();
  DistributedRuntime(const DistributedRuntime&) = delete;
  DistributedRuntime& operator=(const DistributedRuntime&) = delete;
};

}  // namespace periporo
