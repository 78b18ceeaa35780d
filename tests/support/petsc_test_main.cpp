// GoogleTest main for PETSc test executables: PetscInitialize once per process, then every test.
#include <gtest/gtest.h>
#include <petscsys.h>

// Under the asan preset, OpenMPI's initialisation (inside PetscInitialize) keeps allocations it
// never frees. These hooks, read only by the sanitizer runtime, suppress exactly those so that
// LeakSanitizer still reports aspi's own leaks; full stacks are needed to see the MPI frames.
// PETSc 3.18's options block keeps its prefix copy when an option is refused inside it (the
// error return skips PetscOptionsEnd): 32 bytes per refused SNESSetFromOptions, PETSc's own.
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }
extern "C" const char* __lsan_default_suppressions() {
  return "leak:PetscInitialize\nleak:ompi_mpi_init\nleak:PMPI_Init\nleak:libmpi.so\n"
         "leak:libopen-pal.so\nleak:libopen-rte.so\nleak:libpmix.so\nleak:libhwloc.so\n"
         "leak:libevent\nleak:PetscOptionsBegin_Private\n";
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);  // strips the --gtest_* flags before PETSc sees them
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0) return 1;
  const int result = RUN_ALL_TESTS();
  if (PetscFinalize() != 0) return 1;
  return result;
}
