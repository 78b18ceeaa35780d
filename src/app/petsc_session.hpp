// PETSc (and MPI) initialised for the lifetime of a command that needs it, once per process.
#pragma once

#include "core/errors.hpp"
#include "pipeline/petsc_compat.hpp"

namespace aspi::app {

/// PetscInitialize for the lifetime of a pipeline run, unless the process already did it (then
/// PetscFinalize is left to whoever initialised). Other subcommands never start PETSc or MPI.
class PetscSession {
 public:
  PetscSession() {
    PetscBool done = PETSC_FALSE;
    PetscInitialized(&done);
    if (done) return;
    if (PetscInitializeNoArguments() != 0)
      throw core::ComputationError("PETSc", "PetscInitialize failed");
    owner_ = true;
  }
  ~PetscSession() {
    if (owner_) PetscFinalize();
  }
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

 private:
  bool owner_ = false;
};

}  // namespace aspi::app
