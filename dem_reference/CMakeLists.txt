# dem_reference: the embedded DEM engine (library aspi::dem and CLI aspi-dem); nothing from src/.
find_package(OpenMP COMPONENTS CXX)

file(GLOB _dem_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dem/*.cpp)
add_library(aspi_dem STATIC ${_dem_src})
add_library(aspi::dem ALIAS aspi_dem)
target_include_directories(aspi_dem PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(aspi_dem PUBLIC Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json GSL::gsl)
if(OpenMP_CXX_FOUND)
  target_link_libraries(aspi_dem PUBLIC OpenMP::OpenMP_CXX)
endif()
# sqrt and friends without errno: the same correctly rounded results, no branch per call.
target_compile_options(aspi_dem PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
if(ASPI_DEM_NATIVE)
  target_compile_options(aspi_dem PRIVATE -march=native)
  target_compile_definitions(aspi_dem PUBLIC ASPI_DEM_NATIVE=1)
endif()

add_executable(aspi-dem ${CMAKE_CURRENT_SOURCE_DIR}/app/aspi_dem_main.cpp)
target_link_libraries(aspi-dem PRIVATE aspi_dem)
target_compile_options(aspi-dem PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(aspi-dem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
