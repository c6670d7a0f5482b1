# Every third-party dependency comes from Debian packages installed by scripts/setup.sh.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CURL REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(SQLite3 REQUIRED)
# Task files (TOML); Debian ships a compiled toml++.
find_package(tomlplusplus REQUIRED)
# libmujoco-dev's exported target lists /usr/include/libqhull_r; libqhull-dev provides it.
find_package(mujoco REQUIRED)
pkg_check_modules(SECCOMP REQUIRED IMPORTED_TARGET libseccomp)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# Offscreen pictures (src/render): MuJoCo's renderer on OSMesa, PNG by lodepng (no CMake or
# pkg-config file); the episode report's graphs (src/report): Graphviz's libgvc.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
# The drawing canvas as SVG and PNG (src/render/canvas.h): cairo (Debian libcairo2-dev).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)
find_path(LODEPNG_INCLUDE_DIR lodepng.h REQUIRED)
add_library(ifl_lodepng INTERFACE)
target_link_libraries(ifl_lodepng INTERFACE ${LODEPNG_LIBRARY})
target_include_directories(ifl_lodepng SYSTEM INTERFACE ${LODEPNG_INCLUDE_DIR})

# Pin Debian's interpreter: the pyenv shims on PATH would otherwise be found first.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the policy worker embeds and the extension module targets")
find_package(Python 3.11 EXACT REQUIRED COMPONENTS Interpreter Development.Embed Development.Module)
find_package(pybind11 CONFIG REQUIRED)

if(IFL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(IFL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
