# herdbench_check_links_only(<target> ALLOWED <dep>...)
#
# Fails the configure step when <target> links, directly or through the
# libraries it links, anything but the ALLOWED targets. The check runs once
# the whole project is configured, so a dependency added later in any
# CMakeLists.txt is caught too. It reads the targets' LINK_LIBRARIES (and
# INTERFACE_LINK_LIBRARIES of interface libraries); imported targets that are
# allowed are not looked into.
function(herdbench_check_links_only target)
  cmake_parse_arguments(PARSE_ARGV 1 _check "" "" "ALLOWED")
  # A deferred call expands its arguments when it runs: pass them as text.
  cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY \"${PROJECT_SOURCE_DIR}\" CALL _herdbench_check_links_now ${target} ${_check_ALLOWED})")
endfunction()

function(_herdbench_check_links_now target)
  set(allowed ${ARGN})
  set(pending ${target})
  set(seen "")
  while(pending)
    list(POP_FRONT pending current)
    if(current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(imported ${current} IMPORTED)
    if(imported)
      continue()
    endif()
    get_target_property(type ${current} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(deps ${current} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(deps ${current} LINK_LIBRARIES)
    endif()
    if(NOT deps)
      continue()
    endif()
    foreach(dep IN LISTS deps)
      # target_link_libraries() from another folder brackets its entries
      # with ::@(folder) ... ::@ markers.
      if(dep MATCHES "^::@")
        continue()
      endif()
      # $<LINK_ONLY:x> and $<BUILD_INTERFACE:x> name x.
      string(REGEX REPLACE "^\\$<(LINK_ONLY|BUILD_INTERFACE):(.*)>$" "\\2" dep "${dep}")
      if(NOT dep IN_LIST allowed)
        message(FATAL_ERROR
          "${target} must link only ${allowed}, but ${current} links '${dep}'")
      endif()
      if(TARGET ${dep})
        list(APPEND pending ${dep})
      endif()
    endforeach()
  endwhile()
endfunction()
