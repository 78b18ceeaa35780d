// The run frame of aspi-dem's virtual tests: one loop, one set of output files, one exit-code map.
#include "dem/run_frame.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "dem/case_output.hpp"
#include "dem/checkpoint_file.hpp"
#include "io/run_manifest.hpp"
#include "io/stop_signals.hpp"
#include "io/vtu_writer.hpp"

namespace aspi::dem {

namespace {

namespace fs = std::filesystem;

constexpr const char* kCheckpoint = "checkpoint.bin";
constexpr const char* kSnapshotPrefix = "snapshots/particles_";

/// DIR/particles.pvd: every snapshot the manifest lists (this run's and, after --resume, the
/// earlier legs'), in step order (the names sort by their zero-padded step).
std::string particles_pvd(const fs::path& dir) {
  std::vector<io::PvdEntry> entries;
  for (const std::string& name : io::read_manifest(dir)) {
    if (name.rfind(kSnapshotPrefix, 0) != 0 || fs::path(name).extension() != ".vtu") continue;
    const std::string step = fs::path(name).stem().string().substr(10);  // after "particles_"
    entries.push_back({static_cast<double>(std::stol(step)), name});
  }
  return io::pvd_collection(entries);
}

}  // namespace

void Snapshots::write(const Simulation& sim) const {
  out_.write(snapshot_name(sim.steps()), particles_vtu(sim));
}

int run_virtual_test(VirtualTest& test, const CaseSpec& c, const RunRequest& request) {
  const io::StopSignals signals;  // SIGINT, SIGTERM: stop at the end of the chunk of steps
  const io::RunDirectory out(request.out_dir);
  out.journal();  // snapshots and checkpoints of a killed run stay listed (and in the .pvd)
  const Snapshots snapshots(out);
  auto checkpoint = [&]() {
    std::ostringstream body;
    test.save(body);
    out.write(kCheckpoint, with_checksum(body.str()));
  };
  try {
    // 1. The specimen: made afresh, or the state of the last checkpoint.
    if (request.resume) {
      std::istringstream in;
      try {
        in.str(read_checked_checkpoint(out.path() / kCheckpoint));
      } catch (const std::invalid_argument& e) {
        std::cerr << "aspi-dem run: " << e.what() << "\n";
        return 2;
      }
      test.load(in);
      if (!test.loading() && fs::exists(out.path() / "summary.json")) {
        // Finished before: its outputs stand as they are (rewriting them would time no steps).
        std::cerr << "aspi-dem run: the run in " << out.path().string()
                  << " had finished; its outputs are unchanged\n";
        return 0;
      }
    } else {
      test.prepare();
      snapshots.write(test.sim());
    }

    // 2. The loading programme, chunk by chunk: snapshots and checkpoints at their intervals,
    // and a clean stop when a signal asked for one.
    const Simulation& sim = test.sim();
    long last_snapshot = sim.steps();
    long last_checkpoint = sim.steps();
    while (test.loading()) {
      test.advance(snapshots);
      if (c.output.snapshot_every > 0 && sim.steps() - last_snapshot >= c.output.snapshot_every) {
        snapshots.write(sim);
        last_snapshot = sim.steps();
      }
      if (test.checkpoints() && sim.steps() - last_checkpoint >= c.output.checkpoint_every) {
        checkpoint();
        last_checkpoint = sim.steps();
      }
      if (const int sig = io::StopSignals::signal_number()) {
        std::cerr << "aspi-dem run: interrupted by signal " << sig << " at step " << sim.steps();
        if (test.checkpoints()) {
          checkpoint();
          std::cerr << ", checkpointed to " << (out.path() / kCheckpoint).string()
                    << "; continue with `aspi-dem run " << request.case_path << " --out "
                    << request.out_dir << " --resume`\n";
        } else {
          std::cerr << " (a " << c.kind << " run has no checkpoint: run it again)\n";
        }
        io::update_manifest(out.path(), out.written(), request.resume);
        return 128 + sig;
      }
    }

    // 3. The outputs: the last checkpoint and snapshot, history.csv, summary.json, and the
    // manifest (which removes an earlier run's files this one did not write again) before the
    // collection that lists the snapshots.
    if (test.checkpoints()) checkpoint();
    snapshots.write(sim);
    out.write("history.csv", test.history_csv());
    out.write_json("summary.json", test.summary());
    std::set<std::string> written = out.written();
    written.insert("particles.pvd");
    io::update_manifest(out.path(), written, request.resume);
    out.write("particles.pvd", particles_pvd(out.path()));
  } catch (const NumericalFailure& e) {
    std::cerr << "aspi-dem run: numerical failure " << e.what() << "\n";
    return 1;
  } catch (const core::ComputationError& e) {
    std::cerr << "aspi-dem run: numerical failure: " << e.what() << "\n";
    return 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "aspi-dem run: " << request.case_path << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aspi-dem run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace aspi::dem
