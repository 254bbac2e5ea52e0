# A CMake project using an installed libwr (`make install`):
#   cmake -S examples/cmake -B build/ex -DCMAKE_PREFIX_PATH=/usr/local && cmake --build build/ex
# It builds the C example against the shared and the static library, the
# C++17 RAII example, and (if a Fortran compiler is found) the Fortran
# example with the installed module source.  tests/packaging/cmake.sh runs it.
cmake_minimum_required(VERSION 3.16)
project(libwr_examples LANGUAGES C CXX)

set(LIBWR_VERSION_WANTED 0.2 CACHE STRING "version asked of find_package(libwr)")
find_package(libwr ${LIBWR_VERSION_WANTED} CONFIG REQUIRED)
message(STATUS "libwr ${libwr_VERSION} (core-only: ${libwr_CORE_ONLY})")

add_executable(receptance_contact ../c/receptance_contact.c)
target_link_libraries(receptance_contact PRIVATE libwr::wr m)

add_executable(receptance_contact_static ../c/receptance_contact.c)
target_link_libraries(receptance_contact_static PRIVATE libwr::wr_static m)

add_executable(receptance_raii ../cpp/receptance_raii.cpp)
set_target_properties(receptance_raii PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(receptance_raii PRIVATE libwr::wr)

include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  add_executable(receptance_contact_f ${libwr_FORTRAN_SOURCE} ../fortran/receptance_contact.f90)
  target_link_libraries(receptance_contact_f PRIVATE libwr::wr)
endif()
