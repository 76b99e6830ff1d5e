find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 3.0 CONFIG REQUIRED)

pybind11_add_module(_core
  module.cpp
  bind_contact.cpp
  bind_controllers.cpp
  bind_environments.cpp
  bind_integrators.cpp
  bind_model.cpp
  bind_observers.cpp
  bind_params.cpp
  bind_simulation.cpp
  bind_terrain.cpp
  construction_guard.cpp
  conversions.cpp
)
target_link_libraries(_core PRIVATE twowheel::twowheel twowheel_warnings)

# Build time of the extension (docs/performance.md, "Building"). Every binding source includes
# pybind11 and its Eigen, NumPy and STL casters, about 4.5 s of CPU per source to parse: they are
# precompiled once (11 s) for the 12 sources. ccache (4.7) does not cache a compile that uses a
# precompiled header unless configured to be sloppy, so a tree built through a compiler launcher
# (the ccache of a developer's tree) keeps its cache instead.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_twowheel_pch_default OFF)
else()
  set(_twowheel_pch_default ON)
endif()
option(TWOWHEEL_BINDINGS_PCH "Precompile the pybind11 headers of the binding sources" ${_twowheel_pch_default})
if(TWOWHEEL_BINDINGS_PCH)
  target_precompile_headers(_core PRIVATE <pybind11/pybind11.h> <pybind11/eigen.h> <pybind11/numpy.h>
                                          <pybind11/stl.h>)
endif()
# The 12 binding sources in two unity sources of 6 (one per core of a 2-core machine): each
# instantiates pybind11's templates once instead of six times, 84 s of CPU for the binding
# sources against 130 s with the precompiled header alone (docs/performance.md, "Building").
# On by default. The price: in a unity source, names at namespace scope of one binding file (its
# anonymous namespace included) meet those of the other five, so two files may not each define
# a helper of the same name (the compiler says so: a redefinition error, never a silent clash).
# -DTWOWHEEL_BINDINGS_UNITY=OFF compiles them one by one.
option(TWOWHEEL_BINDINGS_UNITY "Compile the binding sources as two unity sources" ON)
if(TWOWHEEL_BINDINGS_UNITY)
  set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
endif()
if(DEFINED SKBUILD_PROJECT_VERSION)
  set(_twowheel_version "${SKBUILD_PROJECT_VERSION}")
else()
  set(_twowheel_version "${PROJECT_VERSION}")
endif()
# In the sanitizer tree (scripts/sanitize.sh) the binding sources at -O0: ASan and UBSan check
# them as fully as at -O1, their compile takes half the time (bind_controllers.cpp 49 s against
# 97 s, one compile each), and the library they call keeps the tree's -O1.
if(TWOWHEEL_SANITIZE)
  target_compile_options(_core PRIVATE -O0)
endif()
target_compile_definitions(_core PRIVATE TWOWHEEL_VERSION="${_twowheel_version}")
install(TARGETS _core DESTINATION twowheel)
