# gaitscope_fit: the search behind `gaitscope fit` (NLopt). Analysis + NLopt.
# Debian's libnlopt-cxx-dev ships NLoptConfig.cmake (target NLopt::nlopt_cxx), libnlopt-dev
# alone NLopt::nlopt; pkg-config `nlopt` as a fallback.
find_package(NLopt CONFIG QUIET)
if(TARGET NLopt::nlopt_cxx)
  set(GAITSCOPE_NLOPT NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(GAITSCOPE_NLOPT NLopt::nlopt)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
  set(GAITSCOPE_NLOPT PkgConfig::NLOPT)
endif()
gaitscope_library(NAME fit PUBLIC gaitscope_analysis PRIVATE ${GAITSCOPE_NLOPT})
# The installed package finds the same NLopt for gaitscope::fit (cmake/gaitscope_install.cmake).
set_property(GLOBAL PROPERTY GAITSCOPE_NLOPT_TARGET ${GAITSCOPE_NLOPT})
