# calibration: fits interface parameters to DEM or lab curves. The DEM engine is its
# virtual laboratory, so the module needs aspi::dem (ASPI_BUILD_DEM on).
aspi_module(NAME calibration PUBLIC_DEPS aspi::core aspi::io aspi::interface aspi::drivers aspi::dem
  GSL::gsl)
