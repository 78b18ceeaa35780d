// Where aspi finds its data (cases/, models/, docs/, the DEM store): installed, built or ASPI_DATA.
#pragma once

#include <filesystem>

namespace aspi::app {

/// The folder that holds aspi's `cases/`, `models/`, `docs/` and `dem_reference/results/`:
/// - the environment variable ASPI_DATA when it is set and not empty;
/// - else, for an installed aspi, `<prefix>/share/aspi` found from the executable's own location
///   (`<prefix>/bin/aspi`), when it holds `cases/`;
/// - else the source tree this program was built from (a binary run from its build tree).
std::filesystem::path data_root();

}  // namespace aspi::app
