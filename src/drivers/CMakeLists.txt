# drivers: element tests (direct shear, pipe-section pull-out) around one interface model, and
# the soil and interface definitions they take (read by cases).
aspi_module(NAME drivers PUBLIC_DEPS aspi::core aspi::io aspi::soil aspi::interface aspi::guidelines)
