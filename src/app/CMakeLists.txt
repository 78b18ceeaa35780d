# app: the `aspi` command line; every subcommand lives in its own file here.
file(GLOB _app_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER _app_src EXCLUDE REGEX ".*/main\\.cpp$")
find_package(Threads REQUIRED)
add_library(aspi_app STATIC ${_app_src})
target_include_directories(aspi_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(aspi_app PUBLIC aspi::core aspi::io aspi::soil aspi::interface
  aspi::guidelines aspi::drivers aspi::pipeline aspi::pipeline_results aspi::cases aspi::calibration aspi::report aspi::uq nlohmann_json::nlohmann_json
  Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(aspi_app PUBLIC CLI11::CLI11)
endif()
target_compile_options(aspi_app PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(aspi_app PUBLIC ASPI_VERSION="${PROJECT_VERSION}")
# Data (cases/, models/, docs/, the DEM store): an installed aspi finds it in share/aspi beside
# its bin/ (app/data_root.hpp), a built one in the source tree; ASPI_DATA overrides both.
include(GNUInstallDirs)
file(RELATIVE_PATH _data_from_bin "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
  "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/aspi")
target_compile_definitions(aspi_app PRIVATE ASPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ASPI_DATA_FROM_BIN="${_data_from_bin}")
add_executable(aspi main.cpp)
target_link_libraries(aspi PRIVATE aspi_app)
set_target_properties(aspi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
