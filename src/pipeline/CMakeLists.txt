# pipeline: beam FE on PETSc with Winkler and interface elements.
aspi_module(NAME pipeline PUBLIC_DEPS aspi::core aspi::io aspi::soil aspi::interface aspi::guidelines PkgConfig::PETSC MPI::MPI_C)
