// libFuzzer harness: any bytes as the content of a pipeline checkpoint, sealed with their
// checksum (so that the reader's checks behind the checksum are what is fuzzed), resumed by a
// small analysis; only a refusal or a diagnosed numerical failure may come out.
#include <petscsys.h>

#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/content_hash.hpp"
#include "core/errors.hpp"
#include "pipeline/pipeline_analysis.hpp"
#include "pipeline/soil_spring.hpp"

namespace {

using aspi::pipeline::PipelineAnalysis;

/// Four elastic elements on bilinear axial and linear transverse springs, a block of ground
/// movement in three increments: small enough to resume thousands of times a second.
aspi::pipeline::PipelineSetup small_setup() {
  using namespace aspi::pipeline;
  PipelineSetup s;
  s.length = 4.0;  // m
  s.elements = 4;
  s.axial = [](double) { return std::make_unique<BilinearSpring>(2e4, 1e-3, 2e4); };
  s.lateral = [](double) { return std::make_unique<LinearSpring>(1e6); };
  s.vertical = [](double) { return std::make_unique<LinearSpring>(1e6); };
  s.ground = {GroundMovement::Kind::step, 0, 2.0, 0.0, 0.01};
  s.stages = {LoadStage{"slide", 0.0, 0.0, 1.0, 3}};
  return s;
}

std::string scratch_file(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string(name) + "_" + std::to_string(::getpid()) + ".ckpt"))
      .string();
}

}  // namespace

// OpenMPI's initialisation keeps allocations it never frees; these hooks, read only by the
// sanitizer runtime, suppress exactly those (as the PETSc test main does).
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }
extern "C" const char* __lsan_default_suppressions() {
  return "leak:PetscInitialize\nleak:ompi_mpi_init\nleak:PMPI_Init\nleak:libmpi.so\n"
         "leak:libopen-pal.so\nleak:libopen-rte.so\nleak:libpmix.so\nleak:libhwloc.so\n"
         "leak:libevent\n";
}

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
  PetscInitialize(argc, argv, nullptr, nullptr);
  // ASPI_FUZZ_SEED=FILE: write the content of a real checkpoint (taken after one increment,
  // without its checksum) to FILE as the corpus seed, and stop.
  if (const char* seed = std::getenv("ASPI_FUZZ_SEED")) {
    const std::string file = scratch_file("aspi_fuzz_seed");
    PipelineAnalysis a(small_setup());
    a.set_checkpoint(file, 1e9);
    int steps = 0;
    a.set_stop_request([&steps] { return ++steps == 1; });
    try {
      a.run();
    } catch (const PipelineAnalysis::Interrupted&) {
    }
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.resize(bytes.size() - sizeof(std::uint64_t));
    std::ofstream(seed, std::ios::binary) << bytes;
    std::filesystem::remove(file);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = scratch_file("aspi_fuzz_checkpoint");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    const std::uint64_t sum = aspi::core::fnv1a64_bytes(data, size);
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  }
  try {
    PipelineAnalysis a(small_setup());
    a.resume_from(file);
    a.run();
  } catch (const PipelineAnalysis::CheckpointRefused&) {
  } catch (const aspi::core::ComputationError&) {
  }
  return 0;
}
