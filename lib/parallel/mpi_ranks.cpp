#include "mpi_ranks.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <utility>
#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef KOLSKY_WITH_MPI
#define OMPI_SKIP_MPICXX 1  // the C interface only: no C++ bindings to link
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace kolsky {

namespace {

// What OpenMPI's mpirun, MPICH/Hydra and Slurm's srun set in each rank's environment.
constexpr const char* kLauncherVariables[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"};

#ifdef KOLSKY_WITH_MPI

int checked_count(std::size_t bytes, const char* what) {
  if (bytes > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error(std::string(what) + ": " + std::to_string(bytes) + " bytes in one message, above MPI's int count");
  return static_cast<int>(bytes);
}

class MpiExchange final : public RankExchange {
 public:
  MpiExchange() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      MPI_Init(nullptr, nullptr);
      owns_mpi_ = true;
    }
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);  // the run's own messages, apart from anyone else's
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }
  ~MpiExchange() override {
    MPI_Comm_free(&comm_);
    if (owns_mpi_) MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void share_ranges(void* data, const std::vector<std::size_t>& byte_offset) override {
    char* base = static_cast<char*>(data);
    if (byte_offset.back() <= static_cast<std::size_t>(INT_MAX)) {
      const auto [count, displ] = int_counts(byte_offset);
      MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, base, count.data(), displ.data(), MPI_BYTE, comm_);
      return;
    }
    // Beyond int offsets: each rank's range from it, in pieces MPI's counts can hold.
    for (int r = 0; r < size_; ++r)
      for (std::size_t at = byte_offset[r]; at < byte_offset[r + 1]; at += kPiece) {
        const std::size_t n = std::min(kPiece, byte_offset[r + 1] - at);
        MPI_Bcast(base + at, static_cast<int>(n), MPI_BYTE, r, comm_);
      }
  }

  void pass_up(const void* send, std::size_t send_bytes, void* receive, std::size_t receive_bytes) override {
    pass(send, send_bytes, rank_ + 1, receive, receive_bytes, rank_ - 1);
  }
  void pass_down(const void* send, std::size_t send_bytes, void* receive, std::size_t receive_bytes) override {
    pass(send, send_bytes, rank_ - 1, receive, receive_bytes, rank_ + 1);
  }

  std::vector<char> gather_all(const std::vector<char>& mine) override {
    const std::uint64_t bytes = mine.size();
    std::vector<std::uint64_t> each(size_, 0);
    MPI_Allgather(&bytes, 1, MPI_UINT64_T, each.data(), 1, MPI_UINT64_T, comm_);
    const std::vector<std::size_t> offset = offsets_of(each);
    std::vector<char> all(offset.back());
    if (offset.back() <= static_cast<std::size_t>(INT_MAX)) {
      const auto [count, displ] = int_counts(offset);
      MPI_Allgatherv(mine.data(), count[rank_], MPI_BYTE, all.data(), count.data(), displ.data(), MPI_BYTE, comm_);
      return all;
    }
    // Beyond int offsets (a whole list of tens of millions of pairs): each rank's part from it, in pieces.
    std::copy(mine.begin(), mine.end(), all.begin() + static_cast<std::ptrdiff_t>(offset[rank_]));
    for (int r = 0; r < size_; ++r)
      for (std::size_t at = offset[r]; at < offset[r + 1]; at += kPiece)
        MPI_Bcast(all.data() + at, static_cast<int>(std::min(kPiece, offset[r + 1] - at)), MPI_BYTE, r, comm_);
    return all;
  }

  std::vector<char> gather_to_first(const std::vector<char>& mine) override {
    const std::uint64_t bytes = mine.size();
    std::vector<std::uint64_t> each(size_, 0);
    MPI_Gather(&bytes, 1, MPI_UINT64_T, each.data(), 1, MPI_UINT64_T, 0, comm_);
    const std::vector<std::size_t> offset = offsets_of(each);  // on rank 0
    std::uint64_t total = offset.back();
    MPI_Bcast(&total, 1, MPI_UINT64_T, 0, comm_);  // every rank takes the same path
    std::vector<char> all(rank_ == 0 ? total : 0);
    if (total <= static_cast<std::uint64_t>(INT_MAX)) {
      const auto [count, displ] = int_counts(offset);
      MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_BYTE, all.data(), count.data(), displ.data(), MPI_BYTE, 0,
                  comm_);
      return all;
    }
    // Beyond int offsets: rank 0 takes each rank's part from it, in pieces.
    if (rank_ != 0) {
      for (std::size_t at = 0; at < mine.size(); at += kPiece)
        MPI_Send(mine.data() + at, static_cast<int>(std::min(kPiece, mine.size() - at)), MPI_BYTE, 0, 1, comm_);
      return all;
    }
    std::copy(mine.begin(), mine.end(), all.begin());
    for (int r = 1; r < size_; ++r)
      for (std::size_t at = offset[r]; at < offset[r + 1]; at += kPiece)
        MPI_Recv(all.data() + at, static_cast<int>(std::min(kPiece, offset[r + 1] - at)), MPI_BYTE, r, 1, comm_,
                 MPI_STATUS_IGNORE);
    return all;
  }

  [[noreturn]] void abort(int status) override {
    MPI_Abort(comm_, status);
    std::_Exit(status);  // MPI_Abort does not return; the compiler cannot know
  }

  double max(double value) override {
    double result = value;
    MPI_Allreduce(&value, &result, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return result;
  }

 private:
  static constexpr std::size_t kPiece = std::size_t{1} << 30;  // bytes a message, within MPI's int counts

  // Where each rank's part of the gathered whole starts, from each rank's size, and the whole's size
  // at the end (size() + 1 entries).
  static std::vector<std::size_t> offsets_of(const std::vector<std::uint64_t>& each) {
    std::vector<std::size_t> offset(each.size() + 1, 0);
    for (std::size_t r = 0; r < each.size(); ++r) offset[r + 1] = offset[r] + static_cast<std::size_t>(each[r]);
    return offset;
  }
  // MPI's int counts and displacements of offsets that fit them.
  std::pair<std::vector<int>, std::vector<int>> int_counts(const std::vector<std::size_t>& offset) const {
    std::vector<int> count(size_), displ(size_);
    for (int r = 0; r < size_; ++r) {
      count[r] = static_cast<int>(offset[r + 1] - offset[r]);
      displ[r] = static_cast<int>(offset[r]);
    }
    return {count, displ};
  }

  void pass(const void* send, std::size_t send_bytes, int to, void* receive, std::size_t receive_bytes, int from) {
    const int dest = to >= 0 && to < size_ ? to : MPI_PROC_NULL;
    const int source = from >= 0 && from < size_ ? from : MPI_PROC_NULL;
    MPI_Sendrecv(send, dest == MPI_PROC_NULL ? 0 : checked_count(send_bytes, "halo"), MPI_BYTE, dest, 0, receive,
                 source == MPI_PROC_NULL ? 0 : checked_count(receive_bytes, "halo"), MPI_BYTE, source, 0, comm_,
                 MPI_STATUS_IGNORE);
  }

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  bool owns_mpi_ = false;
};

#endif

int launcher_world_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"})
    if (const char* s = std::getenv(v)) return std::atoi(s);
  return 0;  // not said before MPI starts
}

}  // namespace

LaunchedRanks start_dealt_ranks() {
  LaunchedRanks r;
#ifdef KOLSKY_WITH_MPI
  r.mpi = started_by_mpi_launcher();
  if (r.mpi) {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r.size);
  }
#endif
  return r;
}

void wait_for_all(const LaunchedRanks& r) {
#ifdef KOLSKY_WITH_MPI
  if (r.mpi) MPI_Barrier(MPI_COMM_WORLD);
#else
  (void)r;
#endif
}

void finish_dealt_ranks(const LaunchedRanks& r) {
#ifdef KOLSKY_WITH_MPI
  if (r.mpi) MPI_Finalize();
#else
  (void)r;
#endif
}

bool started_by_mpi_launcher() {
  for (const char* v : kLauncherVariables)
    if (std::getenv(v)) return true;
  return false;
}

std::unique_ptr<RankExchange> start_launched_ranks() {
  if (!started_by_mpi_launcher() || launcher_world_size() == 1) return nullptr;
#ifdef KOLSKY_WITH_MPI
  auto ex = std::make_unique<MpiExchange>();
  if (ex->size() == 1) return nullptr;
  return ex;
#else
  throw std::runtime_error("launched on " + std::to_string(launcher_world_size()) +
                           " MPI ranks, but this kolsky was built without MPI (install libopenmpi-dev and rebuild), "
                           "so it cannot split a run over them");
#endif
}

}  // namespace kolsky
