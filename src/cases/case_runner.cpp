// Case preparation (input phase) and execution (computation phase), serial or in 2 threads.
#include "cases/case_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>
#include <thread>
#include <utility>

#include "cases/case_setup.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"

namespace aspi::cases {

PreparedCase prepare_case(const std::filesystem::path& file) {
  return prepare_case(cases::read_case_file(file));
}

PreparedCase prepare_case(cases::CaseDefinition definition) {
  PreparedCase p;
  p.definition = std::move(definition);
  const cases::CaseDefinition& c = p.definition;
  p.model = std::make_shared<const interface::CnsInterfaceModel>(c.interface.parameters,
                                                                 c.interface.name);
  if (c.kind == cases::CaseKind::pullout) {
    p.pullout = cases::make_pullout_setup(c);
  } else {
    p.direct_shear = cases::make_direct_shear_setup(c);
  }
  return p;
}

CaseResult run_case(const PreparedCase& prepared) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  r.prepared = prepared;
  const cases::CaseDefinition& c = prepared.definition;
  try {
    if (c.kind == cases::CaseKind::pullout) {
      r.pullout = drivers::run_pullout(*prepared.model, prepared.pullout);
      r.metrics = drivers::pullout_metrics(r.pullout, prepared.pullout.protocol);
    } else {
      r.direct_shear = drivers::run_direct_shear(*prepared.model, prepared.direct_shear);
    }
  } catch (const core::ComputationError&) {
    throw;
  } catch (const std::exception& e) {
    // Name the case (the drivers name the step and displacement where they know them).
    throw core::ComputationError(c.file.string() + " (" + cases::case_kind_name(c.kind) + ")",
                                 e.what());
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

namespace {

/// Number of displacement steps a protocol takes (for scheduling the longest first).
double estimated_steps(const PreparedCase& p) {
  const cases::CaseDefinition& c = p.definition;
  const drivers::ShearProtocol& pr = c.protocol;
  const double travel = pr.cycles > 0 ? 4.0 * pr.amplitude * pr.cycles + pr.post_cyclic_displacement
                                      : pr.monotonic_displacement;
  return travel / c.step;
}

BatchOutcome failure(const std::filesystem::path& file, const std::exception_ptr& error,
                     core::Phase phase) {
  BatchOutcome o;
  o.file = file;
  o.exit_code = core::exit_code_for(error, phase);
  o.message = core::one_line_message(error);
  return o;
}

/// Runs job(i) for every i < n on `threads` threads pulling indices from one counter.
template <class Job>
void parallel_for(std::size_t n, int threads, Job job) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) job(i);
  };
  const int extra = std::max(0, std::min(threads, static_cast<int>(n)) - 1);
  std::vector<std::thread> pool;
  pool.reserve(extra);
  for (int t = 0; t < extra; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace

std::vector<BatchOutcome> run_cases(const std::vector<std::filesystem::path>& files, int threads,
                                    const CaseEdit& edit) {
  const std::size_t n = files.size();
  std::vector<std::optional<PreparedCase>> prepared(n);
  std::vector<BatchOutcome> outcomes(n);
  // Reading a model calibrates n_b by direct shears, so preparation runs in parallel too.
  parallel_for(n, threads, [&](std::size_t i) {
    try {
      if (edit) {
        cases::CaseDefinition d = cases::read_case_file(files[i]);
        edit(d);
        prepared[i] = prepare_case(std::move(d));
      } else {
        prepared[i] = prepare_case(files[i]);
      }
    } catch (...) {
      outcomes[i] = failure(files[i], std::current_exception(), core::Phase::input);
    }
  });
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i)
    if (prepared[i]) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return estimated_steps(*prepared[a]) > estimated_steps(*prepared[b]);
  });
  parallel_for(order.size(), threads, [&](std::size_t k) {
    const std::size_t i = order[k];
    try {
      outcomes[i].file = files[i];
      outcomes[i].result = run_case(*prepared[i]);
    } catch (...) {
      outcomes[i] = failure(files[i], std::current_exception(), core::Phase::computation);
    }
  });
  return outcomes;
}

}  // namespace aspi::cases
