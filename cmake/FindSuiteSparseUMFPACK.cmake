# Debian's SuiteSparse 5.x ships no CMake config: locate UMFPACK (and the AMD/CHOLMOD/config
# libraries it needs) by hand and expose the imported target SuiteSparse::UMFPACK. CXSparse
# (cs_spsolve: triangular solves with a sparse right-hand side on UMFPACK's extracted factors,
# engine/fem/lu_factors) comes with it, from the same package.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
find_library(UMFPACK_LIBRARY umfpack)
find_library(AMD_LIBRARY amd)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
find_library(CXSPARSE_LIBRARY cxsparse)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparseUMFPACK
  REQUIRED_VARS UMFPACK_INCLUDE_DIR UMFPACK_LIBRARY AMD_LIBRARY CHOLMOD_LIBRARY SUITESPARSECONFIG_LIBRARY CXSPARSE_LIBRARY)
if(SuiteSparseUMFPACK_FOUND AND NOT TARGET SuiteSparse::UMFPACK)
  add_library(SuiteSparse::UMFPACK INTERFACE IMPORTED)
  set_target_properties(SuiteSparse::UMFPACK PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${UMFPACK_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${UMFPACK_LIBRARY};${CXSPARSE_LIBRARY};${CHOLMOD_LIBRARY};${AMD_LIBRARY};${SUITESPARSECONFIG_LIBRARY}")
endif()
