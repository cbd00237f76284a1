#include "bhadyn/study/distributed.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "bhadyn/model/threads.hpp"

#ifdef BHADYN_HAVE_MPI
#include <mpi.h>
#endif

namespace bhadyn::study {

namespace {

std::atomic<bool> g_terminate{false};
static_assert(std::atomic<bool>::is_always_lock_free, "request_termination() in a signal handler");

// The bytes of an outcome: a tag, then the fields in declaration order, each by its bytes.
constexpr std::uint32_t kOutcomeTag = 0x4f444842;  // "BHDO"

class ByteWriter {
 public:
  template <typename T>
  void put(const T& value) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  void text(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes_ += s;
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string text() {
    const std::uint32_t n = get<std::uint32_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) throw std::runtime_error("encoded outcome: truncated");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode_outcome(const model::DesignOutcome& o) {
  ByteWriter w;
  w.put(kOutcomeTag);
  w.text(o.variant);
  w.put(static_cast<std::int32_t>(o.status));
  w.text(o.field);
  w.text(o.message);
  w.put(o.operating_rpm);
  w.put(o.nearest_critical_speed);
  w.text(o.nearest_critical_label);
  w.put(o.critical_speed_margin);
  w.put(static_cast<std::uint8_t>(o.operating_in_band ? 1 : 0));
  w.put(static_cast<std::uint32_t>(o.section_peak_moment.size()));
  for (double m : o.section_peak_moment)
    w.put(m);
  w.put(o.peak_dynamic_moment);
  w.put(o.peak_moment_speed);
  w.put(o.max_side_force);
  w.put(o.bit_side_force);
  w.put(o.bit_tilt);
  w.put(o.seconds);
  w.put(static_cast<std::int32_t>(o.rank));
  w.put(static_cast<std::int32_t>(o.mpi_rank));
  return w.take();
}

model::DesignOutcome decode_outcome(const std::string& bytes) {
  ByteReader r(bytes);
  if (r.get<std::uint32_t>() != kOutcomeTag) throw std::runtime_error("encoded outcome: bad tag");
  model::DesignOutcome o;
  o.variant = r.text();
  const auto status = r.get<std::int32_t>();
  if (status < 0 || status > static_cast<std::int32_t>(model::DesignStatus::kCancelled)) {
    throw std::runtime_error("encoded outcome: bad status");
  }
  o.status = static_cast<model::DesignStatus>(status);
  o.field = r.text();
  o.message = r.text();
  o.operating_rpm = r.get<double>();
  o.nearest_critical_speed = r.get<double>();
  o.nearest_critical_label = r.text();
  o.critical_speed_margin = r.get<double>();
  o.operating_in_band = r.get<std::uint8_t>() != 0;
  o.section_peak_moment.resize(r.get<std::uint32_t>());
  for (double& m : o.section_peak_moment)
    m = r.get<double>();
  o.peak_dynamic_moment = r.get<double>();
  o.peak_moment_speed = r.get<double>();
  o.max_side_force = r.get<double>();
  o.bit_side_force = r.get<double>();
  o.bit_tilt = r.get<double>();
  o.seconds = r.get<double>();
  o.rank = r.get<std::int32_t>();
  o.mpi_rank = r.get<std::int32_t>();
  if (!r.at_end()) throw std::runtime_error("encoded outcome: trailing bytes");
  return o;
}

bool mpi_built_in() {
#ifdef BHADYN_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

void request_termination() {
  g_terminate.store(true);
}

bool termination_requested() {
  return g_terminate.load();
}

MpiJob::MpiJob() {
#ifdef BHADYN_HAVE_MPI
  if (!launched_by_mpi()) return;
  // Only the calling thread talks to MPI (the variants run on other threads and hand their
  // outcomes over through a queue).
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  active_ = true;
#endif
}

MpiJob::~MpiJob() {
#ifdef BHADYN_HAVE_MPI
  if (active_ && !abandoned_) MPI_Finalize();
#endif
}

#ifdef BHADYN_HAVE_MPI

namespace {

// The outcomes of this rank's variants, handed from the thread that runs them to the thread that
// talks to MPI.
struct Mailbox {
  std::mutex mutex;
  std::deque<std::pair<int, std::string>> outcomes;  // study index, encoded outcome
  std::atomic<bool> finished{false};
  std::exception_ptr error;

  void push(int index, std::string bytes) {
    std::lock_guard lock(mutex);
    outcomes.emplace_back(index, std::move(bytes));
  }
  std::deque<std::pair<int, std::string>> take() {
    std::lock_guard lock(mutex);
    return std::exchange(outcomes, {});
  }
};

// Runs `mine` on a thread of its own; every outcome goes into the mailbox, marked with the rank.
std::thread start_variants(const std::shared_ptr<Mailbox>& box, const model::DesignStudy& design,
                           std::vector<int> mine, const SweepOptions& options,
                           const Progress& progress, int rank) {
  return std::thread([box, &design, mine = std::move(mine), &options, &progress, rank] {
    try {
      run_variants(design, mine, options, progress,
                   [&](const model::DesignOutcome& o, int index, int, int) {
                     model::DesignOutcome marked = o;
                     marked.mpi_rank = rank;
                     box->push(index, encode_outcome(marked));
                   });
    } catch (...) {
      box->error = std::current_exception();
    }
    box->finished.store(true);
  });
}

std::vector<int> variants_of_rank(int total, int rank, int ranks) {
  std::vector<int> mine;
  for (int i = rank; i < total; i += ranks)
    mine.push_back(i);
  return mine;
}

void pause() {
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

constexpr int kTagOutcome = 1;  // int32 study index, then the encoded outcome
constexpr int kTagDone = 2;     // no payload: the sender delivered all its variants
constexpr int kTagCancel = 3;   // no payload, rank 0 to the others

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return std::string(text, static_cast<std::size_t>(length));
}

// A rank other than 0: sends its outcomes as they finish, then kTagDone; honours kTagCancel.
void serve_root(const std::shared_ptr<Mailbox>& box, Progress& progress) {
  bool sent_done = false;
  while (!sent_done) {
    const bool finished = box->finished.load();  // before take(): nothing is pushed after it
    for (auto& [index, bytes] : box->take()) {
      std::string message(sizeof(std::int32_t), '\0');
      const auto i = static_cast<std::int32_t>(index);
      std::memcpy(message.data(), &i, sizeof i);
      message += bytes;
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kTagOutcome,
               MPI_COMM_WORLD);
    }
    if (finished) {
      MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagDone, MPI_COMM_WORLD);
      sent_done = true;
    }
    int flag = 0;
    MPI_Status status;
    if (MPI_Iprobe(0, kTagCancel, MPI_COMM_WORLD, &flag, &status) == MPI_SUCCESS && flag != 0) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kTagCancel, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      progress.cancel();
    }
    if (g_terminate.load()) {
      progress.cancel();
      return;
    }
    if (!sent_done) pause();
  }
}

// Rank 0's bookkeeping of what arrived.
struct Gather {
  model::DesignSweep& sweep;
  std::vector<bool> have;
  int received = 0;
  Progress& progress;
  const SweepProgress& on_variant;

  void store(int index, const std::string& bytes) {
    const int total = static_cast<int>(sweep.outcomes.size());
    if (index < 0 || index >= total || have[index]) {
      throw std::runtime_error("MPI sweep: an outcome for variant " + std::to_string(index) +
                               " that was not expected");
    }
    sweep.outcomes[index] = decode_outcome(bytes);
    have[index] = true;
    ++received;
    progress.set(static_cast<double>(received) / total,
                 "variant " + std::to_string(received) + " of " + std::to_string(total));
    if (on_variant) on_variant(sweep.outcomes[index], index, received, total);
  }
};

// Receives every message waiting; returns an MPI error text, or "" when all went well.
std::string receive_waiting(Gather& gather, std::vector<bool>& rank_done) {
  for (;;) {
    int flag = 0;
    MPI_Status status;
    int rc = MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (rc != MPI_SUCCESS) return mpi_error_text(rc);
    if (flag == 0) return "";
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::string message(static_cast<std::size_t>(count), '\0');
    rc = MPI_Recv(message.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                  MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (rc != MPI_SUCCESS) return mpi_error_text(rc);
    if (status.MPI_TAG == kTagDone) rank_done[status.MPI_SOURCE] = true;
    if (status.MPI_TAG == kTagOutcome && message.size() >= sizeof(std::int32_t)) {
      std::int32_t index = 0;
      std::memcpy(&index, message.data(), sizeof index);
      gather.store(index, message.substr(sizeof index));
    }
  }
}

// The variants that never arrived: lost with the rank that had them (rank 0's own, when the job
// is terminated under it, are cancelled).
void mark_lost(model::DesignSweep& sweep, const model::DesignStudy& design,
               const std::vector<bool>& have, int ranks, const std::string& why) {
  for (std::size_t i = 0; i < have.size(); ++i) {
    if (have[i]) continue;
    const int owner = static_cast<int>(i) % ranks;
    model::DesignOutcome& o = sweep.outcomes[i];
    o = model::DesignOutcome{};
    o.variant = design.variants[i].name;
    o.mpi_rank = owner;
    o.section_peak_moment.assign(design.sections.size(), std::nan(""));
    o.nearest_critical_speed = o.critical_speed_margin = o.peak_dynamic_moment =
        o.peak_moment_speed = o.max_side_force = o.bit_side_force = o.bit_tilt = std::nan("");
    if (owner == 0) {
      o.status = model::DesignStatus::kCancelled;
      o.message = "cancelled: " + why;
    } else {
      o.status = model::DesignStatus::kFailed;
      o.message = "lost with rank " + std::to_string(owner) + ": " + why;
      if (std::find(sweep.lost_ranks.begin(), sweep.lost_ranks.end(), owner) ==
          sweep.lost_ranks.end()) {
        sweep.lost_ranks.push_back(owner);
      }
    }
  }
}

// Rank 0: its own variants from the mailbox, the others' from MPI, until every rank is done, the
// job is terminated or MPI fails. Returns false when it stopped early (the worker thread may
// still be running: the caller abandons the job).
bool gather_at_root(const std::shared_ptr<Mailbox>& box, Gather& gather,
                    const model::DesignStudy& design, int ranks, Progress& progress) {
  std::vector<bool> rank_done(static_cast<std::size_t>(ranks), false);
  bool cancel_sent = false;
  for (;;) {
    const bool finished = box->finished.load();
    for (auto& [index, bytes] : box->take())
      gather.store(index, bytes);
    if (finished) rank_done[0] = true;
    const std::string error = receive_waiting(gather, rank_done);
    if (!error.empty() || g_terminate.load()) {
      progress.cancel();
      mark_lost(gather.sweep, design, gather.have, ranks,
                error.empty() ? "the MPI job was terminated (a rank ended, or mpirun was stopped)"
                              : "MPI: " + error);
      return false;
    }
    if (std::all_of(rank_done.begin(), rank_done.end(), [](bool d) { return d; })) return true;
    if (progress.cancelled() && !cancel_sent) {
      for (int r = 1; r < ranks; ++r) {
        if (!rank_done[r]) MPI_Send(nullptr, 0, MPI_BYTE, r, kTagCancel, MPI_COMM_WORLD);
      }
      cancel_sent = true;
    }
    pause();
  }
}

}  // namespace

#endif  // BHADYN_HAVE_MPI

model::DesignSweep run_sweep_distributed(const MpiJob& job, const model::DesignStudy& design,
                                         const SweepOptions& options, Progress& progress,
                                         const SweepProgress& on_variant) {
#ifdef BHADYN_HAVE_MPI
  if (job.active() && job.ranks() > 1) {
    options.validate(design);
    const auto t0 = std::chrono::steady_clock::now();
    model::DesignSweep sweep = empty_sweep(design, options);
    const int total = static_cast<int>(design.variants.size());
    sweep.ranks = job.ranks();
    std::vector<int> mine = variants_of_rank(total, job.rank(), job.ranks());
    sweep.threads =
        std::min(model::thread_count(options.threads), std::max(static_cast<int>(mine.size()), 1));
    auto box = std::make_shared<Mailbox>();
    std::thread worker =
        start_variants(box, design, std::move(mine), options, progress, job.rank());
    bool complete = true;
    if (job.root()) {
      progress.set(0.0, "sweep: " + std::to_string(total) + " variants on " +
                            std::to_string(job.ranks()) + " ranks");
      Gather gather{sweep, std::vector<bool>(design.variants.size(), false), 0, progress,
                    on_variant};
      complete = gather_at_root(box, gather, design, job.ranks(), progress);
    } else {
      serve_root(box, progress);
      complete = box->finished.load();
    }
    if (!complete) {
      // Terminated: the running variant may take a while; the caller ends the process without
      // MPI_Finalize, so the thread is left to it.
      worker.detach();
    } else {
      worker.join();
      if (box->error) std::rethrow_exception(box->error);
    }
    if (job.root()) finish_sweep(sweep, options);
    sweep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sweep;
  }
#endif
  model::DesignSweep sweep = run_sweep(design, options, progress, on_variant);
  sweep.ranks = job.ranks();
  return sweep;
}

}  // namespace bhadyn::study
