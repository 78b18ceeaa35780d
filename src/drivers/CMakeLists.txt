# drivers: element tests (direct shear, pipe-section pull-out) around one interface model, and
# the soil and interface model files they take.
aspi_module(NAME drivers PUBLIC_DEPS aspi::core aspi::io aspi::soil aspi::interface aspi::guidelines)
