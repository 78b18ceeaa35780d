# cases: the readers of aspi's case files, each beside its schema (element-test cases, soil and
# interface model files, pipeline cases, uq studies made concrete, calibration specs), and the
# preparation and running of element-test cases.
find_package(Threads REQUIRED)
aspi_module(NAME cases PUBLIC_DEPS aspi::core aspi::io aspi::soil aspi::interface aspi::guidelines
  aspi::drivers aspi::pipeline aspi::pipeline_results aspi::uq aspi::calibration aspi::dem
  Threads::Threads)
