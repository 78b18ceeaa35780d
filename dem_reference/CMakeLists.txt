# dem_reference: the embedded DEM engine (library aspi::dem and CLI aspi-dem); from src/ it uses
# aspi::core and aspi::io only (docs/design.md, "Dependency rule"). It also builds on its own:
#   cmake -S dem_reference -B build-dem && cmake --build build-dem --target aspi-dem
cmake_minimum_required(VERSION 3.25)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # Configured on its own: its dependencies and src/core, src/io are found from here.
  project(aspi_dem LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  option(ASPI_DEM_NATIVE "Compile the DEM engine with -march=native" OFF)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(yaml-cpp REQUIRED)
  find_package(GSL REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/aspi_module.cmake)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../src/core ${CMAKE_CURRENT_BINARY_DIR}/src/core)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../src/io ${CMAKE_CURRENT_BINARY_DIR}/src/io)
endif()

find_package(OpenMP COMPONENTS CXX)

file(GLOB _dem_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dem/*.cpp)
add_library(aspi_dem STATIC ${_dem_src})
add_library(aspi::dem ALIAS aspi_dem)
target_include_directories(aspi_dem PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(aspi_dem PUBLIC Eigen3::Eigen aspi::core aspi::io PRIVATE GSL::gsl)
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
