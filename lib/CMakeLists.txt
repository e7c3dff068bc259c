# lib/: two layers that never mix.
#   method/   the numerical method: kernels, particle sets, neighbours, fluxes
#             and E-fluxes, the pair loops, the stepper (SPH and the
#             finite-volume baseline), domains, boundary models.  It knows no
#             scene and links no TOML or JSON library (tests/layers checks).
#   harness/  what a study needs around it: scenes, runs, sweeps, error norms
#             (through reference/'s quadrature), outputs and provenance.
file(GLOB SPHCONV_METHOD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/method/*.cpp)
file(GLOB SPHCONV_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)

# The run-time provenance (lib/harness/provenance.hpp): where the source tree
# is, and the build's type, flags and compiler.  On this one file only, so
# that a changed flag string does not recompile the library.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/harness/provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "SPHCONV_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";SPHCONV_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";SPHCONV_CXX_FLAGS=\"${SPHCONV_CXX_FLAGS}\";SPHCONV_COMPILE_OPTIONS=\"${SPHCONV_COMPILE_OPTIONS}\";SPHCONV_COMPILER=\"${SPHCONV_COMPILER}\"")

# The pair loops: -fno-trapping-math lets g++ compute both sides of a
# selection in the E-fluxes of numerical_flux.hpp and so vectorise the loops
# (without it an operation under a condition may trap, so the branch stays
# and the loop is scalar).  It changes no value (IEEE results are the same;
# only whether an operation whose result is discarded may run: the checksums
# of `sphconv bench` are bitwise the same with and without it).  The loops
# are compiled for AVX2 and AVX-512 as well as the baseline and chosen at
# load time (lib/method/isa_clones.hpp); -ffp-contract=off on the whole
# method layer (below) keeps every copy to the same bits.  Only the baseline
# copy, which runs
# on a CPU without AVX2, is slower for -fno-trapping-math: in SSE2's two
# doubles the vectorised selections ran slower than the scalar branches
# (stored pairs, Godunov 214 against 310 M pairs/s; docs/performance.md).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/method/flux_kernel.cpp PROPERTIES COMPILE_OPTIONS
  -fno-trapping-math)
# Under the sanitizers the pair loops and the harness are compiled at -O0
# (the rest of the build at -O1, CMakeLists.txt): flux_kernel.cpp's many
# instantiations of the loops, three ISA copies each, took 332 s at -O1 with
# UBSan in a cold sanitizer build (a third of its CPU time) and 82 s at -O0
# (96 s compiled alone; 167 s at -O1 with ASan alone).
# The sanitizers check the same code either way; the tests only run slower.
if("method/flux_kernel.cpp" IN_LIST SPHCONV_SANITIZE_O0)
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/method/flux_kernel.cpp APPEND PROPERTY COMPILE_OPTIONS -O0)
endif()
# No a·b + c fused into an FMA anywhere in the method layer: the vector
# copies of the pair loops (which have FMA: AVX-512) and a build with
# -march=native would otherwise each round differently, and the bitwise
# promises (stored = on the fly, 1 = 2 threads, a translation's shortcut =
# the general motion) would hold only within one copy.  In the default
# build's baseline code there is no FMA to fuse, so nothing changes there.
set(SPHCONV_METHOD_FP_OPTIONS -ffp-contract=off)

# suffix "" is the library; "_faults" the same with the test-only defects of
# lib/method/fault_injection.hpp compiled in (only tests/regression's
# fault-injection test links it).  Only the sources that include
# fault_injection.hpp or cutoff.hpp (the one header that includes it) differ
# between the two, so only they are compiled twice; every other object, the
# whole harness included, is compiled once and put in both (the
# fault-injection test fails if a defect's hook ends up in a shared object,
# where it is a constant false).
set(SPHCONV_FAULT_SENSITIVE_SOURCES "")
foreach(source IN LISTS SPHCONV_METHOD_SOURCES)
  file(STRINGS ${source} _hooks REGEX "#include \"lib/method/(fault_injection|cutoff)\\.hpp\"")
  if(_hooks OR source MATCHES "fault_injection\\.cpp$")
    list(APPEND SPHCONV_FAULT_SENSITIVE_SOURCES ${source})
  endif()
endforeach()
# The hooks must stay where the list above finds them: no harness source and
# no header but cutoff.hpp may include them (a header would carry a hook into
# objects compiled once, without SPHCONV_FAULT_INJECTION).
file(GLOB _headers ${CMAKE_CURRENT_SOURCE_DIR}/method/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.hpp)
list(REMOVE_ITEM _headers ${CMAKE_CURRENT_SOURCE_DIR}/method/cutoff.hpp)
foreach(source IN LISTS SPHCONV_HARNESS_SOURCES _headers)
  file(STRINGS ${source} _hooks REGEX "#include \"lib/method/(fault_injection|cutoff)\\.hpp\"")
  if(_hooks)
    message(FATAL_ERROR "${source} includes a fault-injection hook; only lib/method/*.cpp files may "
                        "(they are compiled twice, with and without SPHCONV_FAULT_INJECTION)")
  endif()
endforeach()
set(SPHCONV_METHOD_SHARED_SOURCES ${SPHCONV_METHOD_SOURCES})
list(REMOVE_ITEM SPHCONV_METHOD_SHARED_SOURCES ${SPHCONV_FAULT_SENSITIVE_SOURCES})

set(_method_deps Eigen3::Eigen Boost::boost GSL::gsl OpenMP::OpenMP_CXX)
add_library(sphconv_method_shared OBJECT ${SPHCONV_METHOD_SHARED_SOURCES})
target_include_directories(sphconv_method_shared PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphconv_method_shared PUBLIC ${_method_deps})
target_compile_options(sphconv_method_shared PRIVATE ${SPHCONV_METHOD_FP_OPTIONS})

add_library(sphconv_harness_shared OBJECT ${SPHCONV_HARNESS_SOURCES})
target_include_directories(sphconv_harness_shared PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphconv_harness_shared PUBLIC ${_method_deps} sphconv_reference PkgConfig::TOMLPP
                      nlohmann_json::nlohmann_json)
target_link_libraries(sphconv_harness_shared PRIVATE CLI11::CLI11)  # its version macro only (provenance.cpp)
target_compile_definitions(sphconv_harness_shared PRIVATE SPHCONV_BUILD_INFO="${SPHCONV_BUILD_INFO}")
# The commit a binary was built from, read at every build (cmake/git_commit.cmake).
set(_git_commit_header ${CMAKE_BINARY_DIR}/generated/sphconv_git_commit.hpp)
add_custom_target(sphconv_git_commit
                  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_git_commit_header}
                          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
                  BYPRODUCTS ${_git_commit_header} VERBATIM)
add_dependencies(sphconv_harness_shared sphconv_git_commit)
target_include_directories(sphconv_harness_shared PRIVATE ${CMAKE_BINARY_DIR}/generated)
if("sphconv_harness_shared" IN_LIST SPHCONV_SANITIZE_O0)
  target_compile_options(sphconv_harness_shared PRIVATE -O0)  # as flux_kernel.cpp above
endif()

foreach(suffix IN ITEMS "" "_faults")
  if(suffix STREQUAL "_faults")
    set(_all EXCLUDE_FROM_ALL)
  else()
    set(_all "")
  endif()
  # The fault-sensitive sources as an object library of their own, which
  # depends on no other target: make starts them first.  (As sources of the
  # static library they waited for every shared object, and the pair
  # loops of flux_kernel.cpp, the longest compile of the build, then ran
  # alone on one core with every test waiting for them.)
  add_library(sphconv_method_own${suffix} OBJECT ${_all} ${SPHCONV_FAULT_SENSITIVE_SOURCES})
  target_include_directories(sphconv_method_own${suffix} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(sphconv_method_own${suffix} PUBLIC ${_method_deps})
  target_compile_options(sphconv_method_own${suffix} PRIVATE ${SPHCONV_METHOD_FP_OPTIONS})
  add_library(sphconv_method${suffix} STATIC ${_all} $<TARGET_OBJECTS:sphconv_method_own${suffix}>
              $<TARGET_OBJECTS:sphconv_method_shared>)
  target_include_directories(sphconv_method${suffix} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphconv>)
  target_link_libraries(sphconv_method${suffix} PUBLIC ${_method_deps})

  add_library(sphconv_harness${suffix} STATIC ${_all} $<TARGET_OBJECTS:sphconv_harness_shared>)
  target_link_libraries(sphconv_harness${suffix} PUBLIC sphconv_method${suffix} sphconv_reference PkgConfig::TOMLPP
                        nlohmann_json::nlohmann_json)
endforeach()
target_compile_definitions(sphconv_method_own_faults PRIVATE SPHCONV_FAULT_INJECTION)
target_compile_definitions(sphconv_method_faults PUBLIC SPHCONV_FAULT_INJECTION)
add_library(sphconv::method ALIAS sphconv_method)
add_library(sphconv::harness ALIAS sphconv_harness)
# The names an installed package exports (sphconv::method, sphconv::harness).
set_target_properties(sphconv_method PROPERTIES EXPORT_NAME method)
set_target_properties(sphconv_harness PROPERTIES EXPORT_NAME harness)

# The method layer must not reach the harness's libraries.
get_target_property(_method_links sphconv_method LINK_LIBRARIES)
foreach(_forbidden IN ITEMS PkgConfig::TOMLPP nlohmann_json::nlohmann_json CLI11::CLI11 sphconv_reference)
  if(_forbidden IN_LIST _method_links)
    message(FATAL_ERROR "lib/method links ${_forbidden}: the method layer must not know scenes or outputs")
  endif()
endforeach()
