# Fails when a source file spells a public herdbench header any other way
# than <herdbench/...>: a quoted or angled include of models/, solvers/,
# control/ or sim/ without the herdbench/ prefix, or of the installed
# conformance headers as "tests/...". bench/, apps/ and tests/ put the source
# root on their include path for their own (uninstalled) headers, so the
# compiler alone would accept the old spelling there.
#
#   cmake -DROOT=<source root> -P check_include_spelling.cmake
#   cmake -DFILES=<file>[;<file>...] -P check_include_spelling.cmake
if(DEFINED ROOT)
  set(_files)
  foreach(_folder models solvers control sim bench apps tests python)
    file(GLOB_RECURSE _found ${ROOT}/${_folder}/*.h ${ROOT}/${_folder}/*.cc
         ${ROOT}/${_folder}/*.in)
    list(APPEND _files ${_found})
  endforeach()
  list(LENGTH _files _count)
  if(_count LESS 100)
    message(FATAL_ERROR "include spelling: only ${_count} sources under ${ROOT}")
  endif()
elseif(DEFINED FILES)
  set(_files ${FILES})
else()
  message(FATAL_ERROR "include spelling: pass -DROOT=<source root> or -DFILES=<files>")
endif()

set(_public "(models|solvers|control|sim)/")
set(_installed_tests "tests/(solvers/conformance/conformance|support/planted_problems)\\.h")
set(_bad)
foreach(_file IN LISTS _files)
  file(STRINGS ${_file} _lines REGEX "^[ \t]*#[ \t]*include")
  foreach(_line IN LISTS _lines)
    if(_line MATCHES "#[ \t]*include[ \t]*[\"<]${_public}"
       OR _line MATCHES "#[ \t]*include[ \t]*\"${_installed_tests}\"")
      list(APPEND _bad "${_file}: ${_line}")
    endif()
  endforeach()
endforeach()
if(_bad)
  list(JOIN _bad "\n  " _report)
  message(FATAL_ERROR "public headers are included as <herdbench/...>; "
                      "these spell them otherwise:\n  ${_report}")
endif()
