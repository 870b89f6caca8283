#include "parallel/comm.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#if defined(CLOGLB_HAVE_MPI) && CLOGLB_HAVE_MPI
#include <mpi.h>
#define CLOGLB_MPI 1
#else
#define CLOGLB_MPI 0
#endif

namespace cloglb::parallel {

bool built_with_mpi() { return CLOGLB_MPI; }

int launched_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MV2_COMM_WORLD_SIZE"})
    if (const char* n = std::getenv(v)) return std::max(1, std::atoi(n));
  return 1;
}

namespace {

#if CLOGLB_MPI
bool mpi_running() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string("MPI ") + what + " failed: " + std::string(text, length));
}
#endif

// Transfers to this rank itself: each receive takes the send of the same tag.
void copy_to_self(int self, std::span<const Comm::Send> sends, const Comm::Receive& r) {
  for (const Comm::Send& s : sends)
    if (s.rank == self && s.tag == r.tag) {
      if (s.bytes != r.bytes)
        throw std::logic_error("a transfer to the same rank has " + std::to_string(s.bytes) +
                               " bytes where " + std::to_string(r.bytes) + " are expected");
      if (r.bytes > 0) std::memcpy(r.data, s.data, r.bytes);
      return;
    }
  throw std::logic_error("a receive from the same rank has no send of tag " +
                         std::to_string(r.tag));
}

}  // namespace

#if CLOGLB_MPI
// Whether an MPI launcher (mpirun, mpiexec, srun with PMI or PMIx) started this process: only then
// is MPI initialised. A plain `cloglb run` stays a plain process: MPI's start-up as a singleton
// costs time and fails where it cannot write its session files (a file-size limit, say).
static bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MV2_COMM_WORLD_SIZE"})
    if (std::getenv(v)) return true;
  const char* forced = std::getenv("CLOGLB_MPI");
  return forced && std::string(forced) == "1";
}
#endif

Session::Session(int& argc, char**& argv) {
#if CLOGLB_MPI
  if (!launched_by_mpi()) return;
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "initialisation");
#else
  (void)argc, (void)argv;
#endif
}

Session::~Session() {
#if CLOGLB_MPI
  if (mpi_running()) MPI_Finalize();
#endif
}

Comm Comm::world() {
#if CLOGLB_MPI
  if (mpi_running()) {
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return Comm(rank, size);
  }
#endif
  return Comm();
}

struct Comm::Pending::Requests {
#if CLOGLB_MPI
  std::vector<MPI_Request> requests;
#endif
};

Comm::Pending::Pending() : requests_(std::make_unique<Requests>()) {}
Comm::Pending::~Pending() = default;
Comm::Pending::Pending(Pending&&) noexcept = default;
Comm::Pending& Comm::Pending::operator=(Pending&&) noexcept = default;

Comm::Pending Comm::start(std::span<const Send> sends, std::span<const Receive> receives) const {
  Pending p;
  for (const Receive& r : receives)
    if (r.rank == rank_) copy_to_self(rank_, sends, r);
#if CLOGLB_MPI
  if (!world_) return p;
  auto& requests = p.requests_->requests;
  requests.reserve(sends.size() + receives.size());
  for (const Receive& r : receives) {
    if (r.rank == rank_) continue;
    requests.emplace_back();
    check(
        MPI_Irecv(r.data, int(r.bytes), MPI_BYTE, r.rank, r.tag, MPI_COMM_WORLD, &requests.back()),
        "receive");
  }
  for (const Send& s : sends) {
    if (s.rank == rank_) continue;
    requests.emplace_back();
    check(
        MPI_Isend(s.data, int(s.bytes), MPI_BYTE, s.rank, s.tag, MPI_COMM_WORLD, &requests.back()),
        "send");
  }
#endif
  return p;
}

void Comm::progress(Pending& p) const {
#if CLOGLB_MPI
  auto& requests = p.requests_->requests;
  if (requests.empty()) return;
  int done = 0;
  check(MPI_Testall(int(requests.size()), requests.data(), &done, MPI_STATUSES_IGNORE), "test");
  if (done) requests.clear();
#else
  (void)p;
#endif
}

void Comm::finish(Pending& p) const {
#if CLOGLB_MPI
  auto& requests = p.requests_->requests;
  if (requests.empty()) return;
  check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "wait");
  requests.clear();
#else
  (void)p;
#endif
}

void Comm::exchange(std::span<const Send> sends, std::span<const Receive> receives) const {
  Pending p = start(sends, receives);
  finish(p);
}

std::vector<std::vector<std::byte>> Comm::all_gather(const void* data, std::size_t bytes) const {
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(size_));
  const auto* first = static_cast<const std::byte*>(data);
  if (!world_ || size_ == 1) {
    out[std::size_t(rank_)].assign(first, first + bytes);
    return out;
  }
#if CLOGLB_MPI
  const int mine = int(bytes);
  std::vector<int> counts(static_cast<std::size_t>(size_)),
      offsets(static_cast<std::size_t>(size_));
  check(MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "gather");
  long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[std::size_t(r)] = int(total);
    total += counts[std::size_t(r)];
  }
  if (total > long(std::numeric_limits<int>::max()))
    throw std::runtime_error("a gather of " + std::to_string(total) +
                             " bytes exceeds MPI's count limit");
  std::vector<std::byte> all(std::size_t(std::max(total, 1L)));
  check(MPI_Allgatherv(data, mine, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE,
                       MPI_COMM_WORLD),
        "gather");
  for (int r = 0; r < size_; ++r) {
    const std::byte* at = all.data() + offsets[std::size_t(r)];
    out[std::size_t(r)].assign(at, at + counts[std::size_t(r)]);
  }
#endif
  return out;
}

Comm::Gathered Comm::gather(const void* data, std::size_t bytes) const {
  Gathered out;
  const auto* first = static_cast<const std::byte*>(data);
  if (!world_ || size_ == 1) {
    out.bytes.assign(first, first + bytes);
    out.offsets = {0, bytes};
    return out;
  }
#if CLOGLB_MPI
  const int mine = int(bytes);
  if (bytes > std::size_t(std::numeric_limits<int>::max()))
    throw std::runtime_error("a gather of " + std::to_string(bytes) +
                             " bytes from one rank exceeds MPI's count limit");
  std::vector<int> counts(static_cast<std::size_t>(size_)),
      offsets(static_cast<std::size_t>(size_));
  check(MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "gather");
  long total = 0;
  if (is_root()) {
    out.offsets.push_back(0);
    for (int r = 0; r < size_; ++r) {
      offsets[std::size_t(r)] = int(total);
      total += counts[std::size_t(r)];
      out.offsets.push_back(std::size_t(total));
    }
  }
  if (total > long(std::numeric_limits<int>::max()))
    throw std::runtime_error("a gather of " + std::to_string(total) +
                             " bytes exceeds MPI's count limit");
  out.bytes.resize(std::size_t(total));
  check(MPI_Gatherv(data, mine, MPI_BYTE, out.bytes.data(), counts.data(), offsets.data(), MPI_BYTE,
                    0, MPI_COMM_WORLD),
        "gather");
#endif
  return out;
}

std::vector<std::byte> Comm::broadcast(const void* data, std::size_t bytes) const {
  const auto* first = static_cast<const std::byte*>(data);
  std::vector<std::byte> out(first, first + (is_root() ? bytes : 0));
#if CLOGLB_MPI
  if (world_ && size_ > 1) {
    std::int64_t n = std::int64_t(out.size());
    check(MPI_Bcast(&n, 1, MPI_INT64_T, 0, MPI_COMM_WORLD), "broadcast");
    out.resize(std::size_t(n));
    check(MPI_Bcast(out.data(), int(n), MPI_BYTE, 0, MPI_COMM_WORLD), "broadcast");
  }
#endif
  return out;
}

void Comm::abort(int exit_code) const {
#if CLOGLB_MPI
  if (world_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  (void)exit_code;
}

namespace {
enum class Reduction { sum, max };
// Values reduced over every rank in place (of a distributed communicator; otherwise kept).
template <class T>
void reduce(bool distributed, T* values, std::size_t count, Reduction r) {
#if CLOGLB_MPI
  if (distributed && count > 0) {
    const MPI_Datatype type = std::is_same_v<T, double> ? MPI_DOUBLE : MPI_INT64_T;
    check(MPI_Allreduce(MPI_IN_PLACE, values, int(count), type,
                        r == Reduction::sum ? MPI_SUM : MPI_MAX, MPI_COMM_WORLD),
          "reduction");
  }
#else
  (void)distributed, (void)values, (void)count, (void)r;
#endif
}
template <class T>
T reduced(bool distributed, T value, Reduction r) {
  reduce(distributed, &value, 1, r);
  return value;
}
}  // namespace

std::int64_t Comm::sum(std::int64_t value) const {
  return reduced(world_ && size_ > 1, value, Reduction::sum);
}
std::int64_t Comm::max(std::int64_t value) const {
  return reduced(world_ && size_ > 1, value, Reduction::max);
}
double Comm::max(double value) const { return reduced(world_ && size_ > 1, value, Reduction::max); }
std::vector<std::int64_t> Comm::sum(std::span<const std::int64_t> values) const {
  std::vector<std::int64_t> out(values.begin(), values.end());
  reduce(world_ && size_ > 1, out.data(), out.size(), Reduction::sum);
  return out;
}

std::vector<double> Comm::sum(std::span<const ExactSum> local) const {
  constexpr int D = ExactSum::kDigits;
  std::vector<std::int64_t> digits(local.size() * D);
  std::vector<double> special(local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    const ExactSum carried = ExactSum::from(local[i].digits(), local[i].special());
    std::copy(carried.digits().begin(), carried.digits().end(), digits.begin() + long(i * D));
    special[i] = carried.special();
  }
#if CLOGLB_MPI
  if (world_ && size_ > 1) {
    // integer sums of digits below 2^32 each: exact for up to 2^31 ranks
    check(MPI_Allreduce(MPI_IN_PLACE, digits.data(), int(digits.size()), MPI_INT64_T, MPI_SUM,
                        MPI_COMM_WORLD),
          "sum");
    check(MPI_Allreduce(MPI_IN_PLACE, special.data(), int(special.size()), MPI_DOUBLE, MPI_SUM,
                        MPI_COMM_WORLD),
          "sum");
  }
#endif
  std::vector<double> out(local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    std::array<std::int64_t, D> d;
    std::copy(digits.begin() + long(i * D), digits.begin() + long((i + 1) * D), d.begin());
    out[i] = ExactSum::from(d, special[i]).value();
  }
  return out;
}

#if CLOGLB_MPI
namespace {

// A sum's digits in compact form: its lowest and highest nonzero digit (after the carries), the
// digits between them, and its non-finite part. A sum of terms of one magnitude spans a few of
// the 72 digits.
void append_compact(const ExactSum& x, std::vector<std::int64_t>& out) {
  const ExactSum carried = ExactSum::from(x.digits(), x.special());
  const auto& d = carried.digits();
  int lo = 0, hi = -1;
  for (int i = 0; i < ExactSum::kDigits; ++i)
    if (d[std::size_t(i)] != 0) {
      if (hi < 0) lo = i;
      hi = i;
    }
  out.push_back(lo);
  out.push_back(hi - lo + 1);
  for (int i = lo; i <= hi; ++i) out.push_back(d[std::size_t(i)]);
  std::int64_t special;
  const double sp = carried.special();
  std::memcpy(&special, &sp, sizeof special);
  out.push_back(special);
}

// Adds a compact sum at `at` to the digits `into` (and its non-finite part to `special`);
// returns the position after it.
std::size_t add_compact(const std::int64_t* at, std::array<std::int64_t, ExactSum::kDigits>& into,
                        double& special) {
  const std::int64_t lo = at[0], count = at[1];
  for (std::int64_t i = 0; i < count; ++i) into[std::size_t(lo + i)] += at[2 + i];
  double sp;
  std::memcpy(&sp, &at[2 + count], sizeof sp);
  special += sp;
  return std::size_t(3 + count);
}

}  // namespace
#endif

std::vector<double> Comm::sum_by_owner(std::span<const ExactSum> local, int group,
                                       std::span<const int> owner) const {
  const std::size_t groups = owner.size();
  if (local.size() != groups * std::size_t(group))
    throw std::logic_error("sum_by_owner: " + std::to_string(local.size()) + " sums for " +
                           std::to_string(groups) + " groups of " + std::to_string(group));
  std::vector<double> out(local.size());
  if (!world_ || size_ == 1) {
    for (std::size_t i = 0; i < local.size(); ++i) out[i] = local[i].value();
    return out;
  }
#if CLOGLB_MPI
  // each nonzero group to its owner: its index, then its sums in compact form
  const auto P = std::size_t(size_);
  std::vector<std::vector<std::int64_t>> to(P);
  for (std::size_t g = 0; g < groups; ++g) {
    bool nonzero = false;
    for (int k = 0; k < group && !nonzero; ++k) {
      const ExactSum& x = local[g * std::size_t(group) + std::size_t(k)];
      nonzero = x.special() != 0;
      for (const std::int64_t d : x.digits()) nonzero |= d != 0;
    }
    if (!nonzero) continue;
    auto& buffer = to[std::size_t(owner[g])];
    buffer.push_back(std::int64_t(g));
    for (int k = 0; k < group; ++k)
      append_compact(local[g * std::size_t(group) + std::size_t(k)], buffer);
  }
  // how much each rank sends each (one small all-to-all), then only the nonzero parts, point to
  // point: a sphere's parts come from the few blocks it touches
  std::vector<int> send_counts(P), receive_counts(P);
  for (std::size_t r = 0; r < P; ++r) send_counts[r] = int(to[r].size());
  check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT,
                     MPI_COMM_WORLD),
        "sum by owner");
  std::vector<std::vector<std::int64_t>> from(P);
  std::vector<Send> sends;
  std::vector<Receive> receives;
  constexpr int kTag = 75;
  for (std::size_t r = 0; r < P; ++r) {
    if (send_counts[r] > 0)
      sends.push_back({int(r), kTag, to[r].data(), to[r].size() * sizeof(std::int64_t)});
    if (receive_counts[r] > 0) {
      from[r].resize(std::size_t(receive_counts[r]));
      receives.push_back({int(r), kTag, from[r].data(), from[r].size() * sizeof(std::int64_t)});
    }
  }
  exchange(sends, receives);
  std::vector<std::int64_t> received;
  for (const auto& part : from) received.insert(received.end(), part.begin(), part.end());
  const long total = long(received.size());
  // the owned groups' sums, over every rank that sent a part, in any order (they are exact)
  std::vector<std::array<std::int64_t, ExactSum::kDigits>> digits;
  std::vector<double> specials;
  std::vector<std::int64_t> index(groups, -1);
  for (std::size_t at = 0; at < std::size_t(total);) {
    const auto g = std::size_t(received[at++]);
    if (index[g] < 0) {
      index[g] = std::int64_t(digits.size() / std::size_t(group));
      digits.resize(digits.size() + std::size_t(group), {});
      specials.resize(specials.size() + std::size_t(group), 0.0);
    }
    for (int k = 0; k < group; ++k) {
      const std::size_t slot = std::size_t(index[g]) * std::size_t(group) + std::size_t(k);
      at += add_compact(&received[at], digits[slot], specials[slot]);
    }
  }
  // every owner's rounded values to every rank (a group no rank sent is zero)
  std::vector<double> mine;
  for (std::size_t g = 0; g < groups; ++g) {
    if (index[g] < 0) continue;
    mine.push_back(double(g));
    for (int k = 0; k < group; ++k) {
      const std::size_t slot = std::size_t(index[g]) * std::size_t(group) + std::size_t(k);
      mine.push_back(ExactSum::from(digits[slot], specials[slot]).value());
    }
  }
  for (const auto& part : all_gather(mine))
    for (std::size_t at = 0; at + std::size_t(group) + 1 <= part.size();
         at += std::size_t(group) + 1) {
      const auto g = std::size_t(part[at]);
      for (int k = 0; k < group; ++k)
        out[g * std::size_t(group) + std::size_t(k)] = part[at + 1 + std::size_t(k)];
    }
#endif
  return out;
}

void Comm::barrier() const {
#if CLOGLB_MPI
  if (world_ && size_ > 1) check(MPI_Barrier(MPI_COMM_WORLD), "barrier");
#endif
}

}  // namespace cloglb::parallel
