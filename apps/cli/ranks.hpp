#pragma once
// The processes of a campaign: one, or the ranks of `mpirun -np R` when tau4d is built with MPI
// (TAU4D_WITH_MPI) and started by mpirun. MPI stays inside ranks.cpp.
#include <string>
#include <vector>

namespace tau4d::cli {

class Ranks {
 public:
  Ranks();  ///< initialises MPI only when started by mpirun
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  /// Every rank's text, in rank order, on rank 0 (empty on the others).
  [[nodiscard]] std::vector<std::string> gather(const std::string& mine) const;
  /// Ends every rank at once (after an error on one of them).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
};

}  // namespace tau4d::cli
