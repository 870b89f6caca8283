#pragma once
// The ranks of a distributed run and the few ways they talk: point-to-point exchanges of byte
// buffers (the halos), gathers to every rank, and reductions whose order does not depend on the
// rank count. Built on MPI when the build found it (CLOGLB_HAVE_MPI in comm.cpp only); otherwise,
// and for Comm::self(), one rank that exchanges with itself, so the same code runs either way.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "core/exact_sum.hpp"

namespace cloglb::parallel {

// Whether this build can run on several ranks.
bool built_with_mpi();
// The rank count an MPI launcher announced in the environment (Open MPI, MPICH's PMI, MVAPICH),
// 1 without one: a build without MPI under mpirun can tell the user instead of running copies.
int launched_ranks();

// Initialises MPI for the life of the object when the build has it and an MPI launcher started
// the process (its environment says so, or CLOGLB_MPI=1), and finalises it after; a no-op
// otherwise. Threads: funnelled (the OpenMP regions make no MPI calls).
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

class Comm {
 public:
  // All ranks of the run (MPI_COMM_WORLD), or one rank when MPI is absent or not initialised.
  static Comm world();
  // This rank alone, even in a distributed run (a serial reference, a one-rank tool).
  static Comm self() { return Comm(); }

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  struct Send {
    int rank, tag;
    const void* data;
    std::size_t bytes;
  };
  struct Receive {
    int rank, tag;
    void* data;
    std::size_t bytes;
  };
  // Posts every receive, then every send, and waits for all: no order of the calls across ranks
  // can deadlock. A transfer to this rank itself is a copy from the send with the same tag.
  void exchange(std::span<const Send> sends, std::span<const Receive> receives) const;
  // The same in two halves, so that work can run while the messages travel: start() posts them
  // (and copies the transfers to this rank at once), progress() lets MPI move them on (without
  // an asynchronous progress thread it moves large messages only inside MPI calls), finish()
  // waits for all. The buffers must stay untouched until finish().
  class Pending {
   public:
    Pending();
    ~Pending();
    Pending(Pending&&) noexcept;
    Pending& operator=(Pending&&) noexcept;

   private:
    friend class Comm;
    struct Requests;
    std::unique_ptr<Requests> requests_;
  };
  Pending start(std::span<const Send> sends, std::span<const Receive> receives) const;
  void progress(Pending& p) const;
  void finish(Pending& p) const;

  // Every rank's bytes, in rank order, on every rank.
  std::vector<std::vector<std::byte>> all_gather(const void* data, std::size_t bytes) const;
  template <class T>
  std::vector<std::vector<T>> all_gather(const std::vector<T>& mine) const {
    const auto raw = all_gather(mine.data(), mine.size() * sizeof(T));
    std::vector<std::vector<T>> out(raw.size());
    for (std::size_t r = 0; r < raw.size(); ++r) {
      out[r].resize(raw[r].size() / sizeof(T));
      if (!raw[r].empty()) std::memcpy(out[r].data(), raw[r].data(), raw[r].size());
    }
    return out;
  }
  // Every rank's bytes, in rank order, on the root only (empty elsewhere): rank r's are
  // bytes[offsets[r] .. offsets[r + 1]), in one buffer (a grid's worth is not copied again).
  struct Gathered {
    std::vector<std::byte> bytes;
    std::vector<std::size_t> offsets;
    std::size_t size(int rank) const { return offsets[rank + 1] - offsets[rank]; }
    const std::byte* at(int rank) const { return bytes.data() + offsets[rank]; }
  };
  Gathered gather(const void* data, std::size_t bytes) const;
  // The root's bytes on every rank.
  std::vector<std::byte> broadcast(const void* data, std::size_t bytes) const;
  // Ends every rank of the run with this exit code (MPI_Abort): for an error one rank meets
  // while the others may be waiting for it. On one rank it only returns.
  void abort(int exit_code) const;
  // Integer sum and maximum (exact, so their order is immaterial).
  std::int64_t sum(std::int64_t value) const;
  std::int64_t max(std::int64_t value) const;
  // Logical or: whether any rank says so (a rank that fails tells the others to stop together).
  bool any(bool value) const { return max(std::int64_t(value ? 1 : 0)) != 0; }
  std::int64_t min(std::int64_t value) const { return -max(-value); }
  double max(double value) const;
  // Element-wise integer sums.
  std::vector<std::int64_t> sum(std::span<const std::int64_t> values) const;
  // Sums over the ranks, each exact until its final rounding: the same bits on any rank count.
  std::vector<double> sum(std::span<const ExactSum> local) const;
  double sum(const ExactSum& local) const { return sum({&local, 1})[0]; }
  // The same for many groups of `group` sums each, where group g is nonzero on a few ranks
  // only (a sphere's loads, on the blocks its markers fall in): each rank sends its nonzero
  // groups, in compact form, to the group's owner rank (owner[g]), which adds them up exactly and
  // rounds; then every rank gets every group's values. The same bits as sum(), with traffic in
  // proportion to the nonzero partial sums and the groups' values, not to groups x ranks.
  std::vector<double> sum_by_owner(std::span<const ExactSum> local, int group,
                                   std::span<const int> owner) const;
  void barrier() const;

 private:
  Comm() = default;
  Comm(int rank, int size) : rank_(rank), size_(size), world_(true) {}
  int rank_ = 0, size_ = 1;
  bool world_ = false;
};

}  // namespace cloglb::parallel
