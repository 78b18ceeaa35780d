// Checkpoints of a pipeline analysis: the committed state in global node order, written
// atomically on rank 0 and read back by any number of ranks for a restart.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/content_hash.hpp"
#include "pipeline/gather_to_zero.hpp"
#include "pipeline/pipeline_analysis.hpp"

namespace aspi::pipeline {

namespace {

// Format 5 writes the load position and the step records field by field, so that equal states
// give equal files (format 4 wrote them as raw structs, padding bytes included). Format 4 added
// the converged state before the last one (the predictor's secant) and the increments of the
// steps a repeated step starts from; every format from 3 on ends with the FNV-1a 64 hash of every
// byte before it.
constexpr char kMagic[8] = {'A', 'S', 'P', 'I', 'P', 'C', 'K', '5'};
constexpr std::size_t kChecksumBytes = sizeof(std::uint64_t);

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Appends raw bytes of trivially copyable values; Reader takes them back in the same order.
class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <class T>
  void put_array(const T* v, std::size_t n) {
    put<std::uint64_t>(n);
    const char* p = reinterpret_cast<const char*>(v);
    bytes.insert(bytes.end(), p, p + n * sizeof(T));
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  Reader(const std::vector<char>& bytes, const std::string& file) : bytes_(bytes), file_(file) {}
  template <class T>
  T get() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> get_array() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) fail("truncated");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  std::size_t left() const { return bytes_.size() - pos_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw PipelineAnalysis::CheckpointRefused("checkpoint " + file_ + ": " + why);
  }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - pos_) fail("truncated");
    if (n == 0) return;  // an empty array: nothing to copy (and no pointer to copy to)
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  const std::vector<char>& bytes_;
  std::string file_;
  std::size_t pos_ = 0;
};

// The load position and the step records, field by field.
void put_position(Writer& w, const PipelineAnalysis::LoopState& at) {
  w.put<std::int32_t>(at.stage);
  w.put(at.lambda);
  w.put(at.dl);
  w.put<std::int32_t>(at.step);
  w.put(at.dl_last);
}

PipelineAnalysis::LoopState get_position(Reader& r) {
  PipelineAnalysis::LoopState at;
  at.stage = r.get<std::int32_t>();
  at.lambda = r.get<double>();
  at.dl = r.get<double>();
  at.step = r.get<std::int32_t>();
  at.dl_last = r.get<double>();
  return at;
}

static_assert(sizeof(StepRecord) == 168,
              "a StepRecord field was added or removed: write and read it in put_record and "
              "get_record, and change the checkpoint format");
constexpr std::size_t kRecordBytes = 5 * sizeof(std::int32_t) + 18 * sizeof(double);

void put_record(Writer& w, const StepRecord& h) {
  for (const int v : {h.stage, h.step, h.cycle, h.newton_iterations, h.cuts})
    w.put<std::int32_t>(v);
  for (const double v : {h.lambda, h.dT, h.pressure, h.ground_factor, h.N_max, h.N_min, h.eps_max,
                         h.eps_min, h.ux_start, h.ux_end, h.sigma_vm_max, h.eps_bending_max})
    w.put(v);
  for (const auto* reaction : {&h.reaction_start, &h.reaction_end})
    for (const double v : *reaction) w.put(v);
}

std::vector<StepRecord> get_records(Reader& r) {
  const auto n = r.get<std::uint64_t>();
  if (n > r.left() / kRecordBytes) r.fail("truncated");
  std::vector<StepRecord> records(n);
  for (StepRecord& h : records) {
    for (int* v : {&h.stage, &h.step, &h.cycle, &h.newton_iterations, &h.cuts})
      *v = r.get<std::int32_t>();
    for (double* v :
         {&h.lambda, &h.dT, &h.pressure, &h.ground_factor, &h.N_max, &h.N_min, &h.eps_max,
          &h.eps_min, &h.ux_start, &h.ux_end, &h.sigma_vm_max, &h.eps_bending_max})
      *v = r.get<double>();
    for (auto* reaction : {&h.reaction_start, &h.reaction_end})
      for (double& v : *reaction) v = r.get<double>();
  }
  return records;
}

/// What a checkpoint must agree on with the analysis that resumes it.
struct Fingerprint {
  std::int64_t elements = 0, stages = 0;
  double length = 0.0;
  std::uint64_t inputs = 0;  // the input digest, pipe, load programme, ground and ends
  bool operator==(const Fingerprint& o) const {
    return elements == o.elements && stages == o.stages && length == o.length && inputs == o.inputs;
  }
};

template <class T>
std::uint64_t hash_bytes(const T& value, std::uint64_t h) {
  return core::fnv1a64_bytes(&value, sizeof value, h);
}

Fingerprint fingerprint(const PipelineSetup& s) {
  Fingerprint f;
  f.elements = s.elements;
  f.stages = static_cast<std::int64_t>(s.stages.size());
  f.length = s.length;
  std::uint64_t h = core::fnv1a64(s.input_digest);
  for (const double v : {s.pipe.D, s.pipe.t, s.pipe.E, s.pipe.nu, s.pipe.alpha})
    h = hash_bytes(v, h);
  for (const LoadStage& st : s.stages)
    for (const double v : {st.dT, st.pressure, st.ground_factor, double(st.steps)})
      h = hash_bytes(v, h);
  // The ground movement at every node at ground factor 1, and the end conditions.
  for (std::int64_t i = 0; i <= s.elements; ++i)
    h = hash_bytes(s.ground.at(static_cast<double>(i) * s.length / s.elements, 1.0), h);
  for (const auto* held : {&s.fixed_start, &s.fixed_end})
    for (const bool b : *held) h = hash_bytes(b, h);
  for (const auto* value : {&s.prescribed_start, &s.prescribed_end}) h = hash_bytes(*value, h);
  f.inputs = h;
  return f;
}

/// A block length stored as a double: a whole number in [0, limit], else the file is refused.
std::size_t block_length(double stored, std::size_t limit, const Reader& r) {
  if (!(stored >= 0.0 && stored <= static_cast<double>(limit)) || stored != std::floor(stored))
    r.fail("soil or element states of another model (a block length of " + std::to_string(stored) +
           ")");
  return static_cast<std::size_t>(stored);
}

void require_finite(const std::vector<double>& values, const char* what, const Reader& r) {
  for (const double v : values)
    if (!std::isfinite(v)) r.fail(std::string("a value that is not finite in the ") + what);
}

/// The load-programme position a checkpoint may hold: a stage of this analysis (or the end),
/// load factors within [0, 1], increments that are not negative.
void check_position(const PipelineAnalysis::LoopState& at, std::size_t stages, const Reader& r) {
  const bool within = at.stage >= 0 && static_cast<std::size_t>(at.stage) <= stages &&
                      at.step >= 0 && at.lambda >= 0.0 && at.lambda <= 1.0 && at.dl >= 0.0 &&
                      at.dl <= 1.0 && at.dl_last >= 0.0 && at.dl_last <= 1.0;
  if (!within) r.fail("a load-programme position outside this analysis's stages");
}

void check_record(const StepRecord& h, std::size_t stages, const Reader& r) {
  const double values[] = {h.lambda,
                           h.dT,
                           h.pressure,
                           h.ground_factor,
                           h.N_max,
                           h.N_min,
                           h.eps_max,
                           h.eps_min,
                           h.ux_start,
                           h.ux_end,
                           h.sigma_vm_max,
                           h.eps_bending_max,
                           h.reaction_start[0],
                           h.reaction_start[1],
                           h.reaction_start[2],
                           h.reaction_end[0],
                           h.reaction_end[1],
                           h.reaction_end[2]};
  for (const double v : values)
    if (!std::isfinite(v)) r.fail("a value that is not finite in the step history");
  if (h.stage < 0 || static_cast<std::size_t>(h.stage) >= stages || h.step < 0 || h.cycle < 0 ||
      h.newton_iterations < 0 || h.cuts < 0)
    r.fail("a step history record outside this analysis's stages");
}

}  // namespace

void PipelineAnalysis::set_checkpoint(std::string file, double interval_s) {
  if (!(interval_s >= 0.0)) throw std::invalid_argument("checkpoint interval must be >= 0 s");
  checkpoint_file_ = std::move(file);
  checkpoint_interval_s_ = interval_s;
}

void PipelineAnalysis::resume_from(std::string file) { resume_file_ = std::move(file); }

bool PipelineAnalysis::checkpoint_after_step(const LoopState& at) {
  ++increments_;
  int stop = (stop_requested_ && stop_requested_()) ||
                     (max_increments_ >= 0 && increments_ >= max_increments_)
                 ? 1
                 : 0;
  int any_stop = 0;
  MPI_Allreduce(&stop, &any_stop, 1, MPI_INT, MPI_MAX, comm_);
  if (checkpoint_file_.empty()) return any_stop != 0;
  const bool finished = at.stage >= static_cast<int>(setup_.stages.size());
  // Rank 0's clock decides, so that every rank takes part in the same writes.
  int due = (wall_seconds() - last_checkpoint_s_ >= checkpoint_interval_s_) ? 1 : 0;
  MPI_Bcast(&due, 1, MPI_INT, 0, comm_);
  if (due || finished || any_stop) write_checkpoint(at);
  return any_stop != 0;
}

void PipelineAnalysis::write_checkpoint(const LoopState& at) {
  // One block per owned node, prefixed by its length: the committed state of the element that
  // starts at the node (its fibres; none for an elastic section or the last node), then the
  // node's soil springs.
  std::vector<double> local;
  std::vector<double> node_state;
  const bool element_states = element_state_size() > 0;
  for (PetscInt k = 0; k < xm_; ++k) {
    node_state.clear();
    if (element_states && xs_ + k < setup_.elements) save_element(xs_ + k, node_state);
    for (const auto* s : {axial_[k].get(), lateral_[k].get(), vertical_[k].get()})
      if (s) s->save_state(node_state);
    local.push_back(static_cast<double>(node_state.size()));
    local.insert(local.end(), node_state.begin(), node_state.end());
  }
  const std::vector<double> springs = gather_owned_to_zero(local, comm_);
  // The solution in global (natural) order.
  const std::vector<double> x_all = gather_nodes_(X_);
  const std::vector<double> x_prev_all = gather_nodes_(X_prev_);  // the predictor's secant
  // The repeated steps' increments: their loads (6 per step) and the increments one after the
  // other, each in global order.
  std::vector<double> repeat_loads, repeat_dx;
  for (std::size_t k = 0; k < repeats_.size(); ++k) {
    const StepLoads& l = repeats_.loads(k);
    repeat_loads.insert(repeat_loads.end(), l.from.begin(), l.from.end());
    repeat_loads.insert(repeat_loads.end(), l.to.begin(), l.to.end());
    const std::vector<double>& mine = repeats_.increment(k);
    const std::vector<double> dx = gather_owned_to_zero(mine, comm_);
    repeat_dx.insert(repeat_dx.end(), dx.begin(), dx.end());
  }
  if (rank_ == 0) {
    Writer w;
    w.bytes.insert(w.bytes.end(), kMagic, kMagic + sizeof(kMagic));
    w.put(fingerprint(setup_));
    put_position(w, at);
    w.put_array(x_all.data(), x_all.size());
    w.put_array(x_prev_all.data(), x_prev_all.size());
    w.put_array(repeat_loads.data(), repeat_loads.size());
    w.put_array(repeat_dx.data(), repeat_dx.size());
    w.put_array(springs.data(), springs.size());
    w.put<std::uint64_t>(history_.size());
    for (const StepRecord& h : history_) put_record(w, h);
    const std::string extra = extra_save_ ? extra_save_() : std::string();
    w.put_array(extra.data(), extra.size());
    w.put(core::fnv1a64_bytes(w.bytes.data(), w.bytes.size()));
    // Atomic: a reader sees the old checkpoint or the new one, never half of one.
    const std::string tmp = checkpoint_file_ + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out.write(w.bytes.data(), static_cast<std::streamsize>(w.bytes.size()));
      if (!out) throw std::runtime_error("cannot write checkpoint " + tmp);
    }
    std::filesystem::rename(tmp, checkpoint_file_);
  }
  last_checkpoint_s_ = wall_seconds();
}

PipelineAnalysis::LoopState PipelineAnalysis::read_checkpoint() {
  // Some checks concern the states a rank holds; a file refused on one rank is refused on all
  // (none may go on into the collective solve), with the message of the lowest rank refusing it.
  std::string why;
  LoopState at;
  try {
    at = read_checkpoint_content();
  } catch (const CheckpointRefused& e) {
    why = e.what();
  }
  int size = 1;
  MPI_Comm_size(comm_, &size);
  const int mine = why.empty() ? size : rank_;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm_);
  if (first == size) return at;
  int length = static_cast<int>(why.size());
  MPI_Bcast(&length, 1, MPI_INT, first, comm_);
  why.resize(static_cast<std::size_t>(length));
  MPI_Bcast(why.data(), length, MPI_CHAR, first, comm_);
  throw CheckpointRefused(why);
}

PipelineAnalysis::LoopState PipelineAnalysis::read_checkpoint_content() {
  std::ifstream in(resume_file_, std::ios::binary);
  if (!in) throw CheckpointRefused("cannot open checkpoint " + resume_file_);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader r(bytes, resume_file_);
  char magic[sizeof(kMagic)];
  for (char& c : magic) c = r.get<char>();
  if (std::memcmp(magic, kMagic, sizeof(kMagic) - 1) != 0)
    r.fail("not an aspi pipeline checkpoint");
  if (magic[sizeof(kMagic) - 1] != kMagic[sizeof(kMagic) - 1])
    r.fail("written by another version of aspi (checkpoint format " +
           std::string(1, magic[sizeof(kMagic) - 1]) + ", this one reads " +
           std::string(1, kMagic[sizeof(kMagic) - 1]) +
           ", which carries a checksum); run again without --resume");
  // The checksum over the whole content: a changed or cut file is refused before it is read.
  std::uint64_t stored = 0;
  if (bytes.size() < sizeof(kMagic) + kChecksumBytes) r.fail("truncated");
  std::memcpy(&stored, bytes.data() + bytes.size() - kChecksumBytes, kChecksumBytes);
  bytes.resize(bytes.size() - kChecksumBytes);
  if (core::fnv1a64_bytes(bytes.data(), bytes.size()) != stored)
    r.fail(
        "damaged (its checksum does not match its content: changed or cut short); run again "
        "without --resume");
  if (!(r.get<Fingerprint>() == fingerprint(setup_)))
    r.fail(
        "written for other inputs (case file, the files it includes, mesh, pipe, loads, ground "
        "movement or ends)");
  // The checksum shows that aspi wrote the content; what follows also checks that the content
  // is one this analysis can continue from (positions, sizes, finite values), so that nothing
  // is read past its block and no NaN enters a result.
  const LoopState at = get_position(r);
  check_position(at, setup_.stages.size(), r);
  const std::vector<double> x = r.get_array<double>();
  const std::vector<double> x_prev = r.get_array<double>();
  const std::vector<double> repeat_loads = r.get_array<double>();
  const std::vector<double> repeat_dx = r.get_array<double>();
  const std::vector<double> springs = r.get_array<double>();
  std::vector<StepRecord> history = get_records(r);
  const std::vector<char> extra = r.get_array<char>();
  const PetscInt n_nodes = setup_.elements + 1;
  if (static_cast<PetscInt>(x.size()) != n_nodes * kDofsPerNode || x_prev.size() != x.size())
    r.fail("wrong solution size");
  require_finite(x, "solution", r);
  require_finite(x_prev, "previous solution", r);
  const std::size_t repeated = repeat_loads.size() / 6;
  if (repeat_loads.size() % 6 != 0 || repeated > repeats_.capacity() ||
      repeat_dx.size() != repeated * x.size())
    r.fail("wrong size of the repeated steps' increments");
  require_finite(repeat_loads, "repeated steps' loads", r);
  require_finite(repeat_dx, "repeated steps' increments", r);
  require_finite(springs, "soil or element states", r);
  for (const StepRecord& h : history) check_record(h, setup_.stages.size(), r);
  // Every node block must have the length this model's states take (a block of another length
  // would be read past its end); the freshly built states give the lengths.
  std::vector<std::size_t> spring_lengths(static_cast<std::size_t>(xm_));
  for (PetscInt k = 0; k < xm_; ++k) {
    std::vector<double> scratch;
    for (const auto* s : {axial_[k].get(), lateral_[k].get(), vertical_[k].get()})
      if (s) s->save_state(scratch);
    spring_lengths[static_cast<std::size_t>(k)] = scratch.size();
  }
  history_ = std::move(history);

  // The owned part of the solution.
  NodeDofs* xa;
  petsc_check(DMDAVecGetArray(da_, X_, &xa), "DMDAVecGetArray");
  for (PetscInt i = xs_; i < xs_ + xm_; ++i)
    std::memcpy(&xa[i], x.data() + kDofsPerNode * i, sizeof(NodeDofs));
  petsc_check(DMDAVecRestoreArray(da_, X_, &xa), "DMDAVecRestoreArray");
  petsc_check(DMDAVecGetArray(da_, X_prev_, &xa), "DMDAVecGetArray");
  for (PetscInt i = xs_; i < xs_ + xm_; ++i)
    std::memcpy(&xa[i], x_prev.data() + kDofsPerNode * i, sizeof(NodeDofs));
  petsc_check(DMDAVecRestoreArray(da_, X_prev_, &xa), "DMDAVecRestoreArray");
  repeats_.clear();
  for (std::size_t k = 0; k < repeated; ++k) {
    StepLoads l;
    std::copy_n(repeat_loads.data() + 6 * k, 3, l.from.begin());
    std::copy_n(repeat_loads.data() + 6 * k + 3, 3, l.to.begin());
    const double* mine = repeat_dx.data() + k * x.size() + kDofsPerNode * xs_;
    repeats_.restore(l, std::vector<double>(mine, mine + kDofsPerNode * xm_));
  }
  // Walk the node blocks: element states where the element is held, soil states where the node
  // is owned.
  const bool element_states = element_state_size() > 0;
  std::size_t pos = 0;
  for (PetscInt i = 0; i < n_nodes; ++i) {
    if (pos >= springs.size()) r.fail("truncated soil states");
    const double stored = springs[pos++];
    const std::size_t n = block_length(stored, springs.size() - pos, r);
    const double* p = springs.data() + pos;
    const std::size_t element_length =
        element_states && i < setup_.elements ? static_cast<std::size_t>(element_state_size()) : 0;
    if (element_length > n) r.fail("element states missing");
    if (i >= xs_ && i < xs_ + xm_ &&
        n != element_length + spring_lengths[static_cast<std::size_t>(i - xs_)])
      r.fail("soil or element states of another model");
    if (element_states && i < setup_.elements) {
      if (i >= e_begin_ && i < e_end_) {  // held here: owned or ghost
        restore_element(i, p);
      } else {
        p += element_state_size();
      }
    }
    if (i >= xs_ && i < xs_ + xm_) {
      const PetscInt k = i - xs_;
      for (auto* s : {axial_[k].get(), lateral_[k].get(), vertical_[k].get()})
        if (s) s->restore_state(p);
      if (p != springs.data() + pos + n) r.fail("soil or element states of another model");
    }
    pos += n;
  }
  // The caller's block (the run's output accumulators): whatever its reader throws means a
  // checkpoint that cannot be continued from.
  if (extra_load_) {
    try {
      extra_load_(std::string(extra.begin(), extra.end()));
    } catch (const CheckpointRefused&) {
      throw;
    } catch (const std::exception& e) {
      r.fail(std::string("its run record cannot be read (") + e.what() + ")");
    }
  }
  trial_valid_ = false;
  resumed_ = true;
  last_checkpoint_s_ = wall_seconds();
  return at;
}

}  // namespace aspi::pipeline
