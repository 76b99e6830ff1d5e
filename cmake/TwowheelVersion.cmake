# twowheel_project_version(<out-var>): the project's version, from pyproject.toml alone.
# In a scikit-build-core build it is SKBUILD_PROJECT_VERSION (pyproject.toml's [project]
# version); in a plain CMake configure it is read from that same line of pyproject.toml.
# project(VERSION) takes only numbers, so a suffix such as ".dev1" or "rc1" is dropped here;
# TWOWHEEL_VERSION_STRING keeps the whole string.
function(twowheel_project_version out_var)
  if(DEFINED SKBUILD_PROJECT_VERSION)
    set(full "${SKBUILD_PROJECT_VERSION}")
  else()
    set(pyproject "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml")
    file(STRINGS "${pyproject}" lines REGEX "^version[ \t]*=")
    list(LENGTH lines count)
    if(NOT count EQUAL 1)
      message(FATAL_ERROR "twowheel: expected one `version = \"...\"` line in ${pyproject}, found ${count}")
    endif()
    string(REGEX REPLACE "^version[ \t]*=[ \t]*\"([^\"]*)\".*$" "\\1" full "${lines}")
  endif()
  string(REGEX MATCH "^[0-9]+(\\.[0-9]+)*" numeric "${full}")
  if(numeric STREQUAL "")
    message(FATAL_ERROR "twowheel: the version \"${full}\" does not start with a number")
  endif()
  set(${out_var} "${numeric}" PARENT_SCOPE)
  set(TWOWHEEL_VERSION_STRING "${full}" CACHE INTERNAL "twowheel's version as pyproject.toml writes it")
endfunction()
