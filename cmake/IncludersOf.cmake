# tdem_includers_of(<out> <src dir> <header>): the .cpp files under <src dir>/tdem that include
# <header> (a path like "tdem/thermal/ConductanceLaw.hpp"), directly or through other tdem
# headers. Only `#include "tdem/..."` lines are followed, as the sources write them; a line inside
# an #if counts as included, so the list can only be too long, never too short.
#
# Used to compile the sources that depend on the conductance-law registry a second time with a
# test's extra law (tests/CMakeLists.txt); the rest are shared with the library. Run as a script
# (cmake -DSRC=... -DHEADER=... -DEXPECTED=... -P IncludersOf.cmake) it checks that the list the
# build was configured with is still right.
if(CMAKE_SCRIPT_MODE_FILE)
    cmake_minimum_required(VERSION 3.25) # the project's policies (IN_LIST) in script mode too
endif()

function(tdem_includers_of out src header)
    file(GLOB_RECURSE files "${src}/tdem/*.hpp" "${src}/tdem/*.cpp")
    set(reached "${header}")
    set(grown TRUE)
    while(grown)
        set(grown FALSE)
        foreach(file IN LISTS files)
            file(RELATIVE_PATH name "${src}" "${file}")
            if(name IN_LIST reached)
                continue()
            endif()
            file(STRINGS "${file}" includes REGEX "^#include \"tdem/")
            foreach(line IN LISTS includes)
                string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
                if(included IN_LIST reached)
                    list(APPEND reached "${name}")
                    set(grown TRUE)
                    break()
                endif()
            endforeach()
        endforeach()
    endwhile()
    set(sources "")
    foreach(name IN LISTS reached)
        if(name MATCHES "\\.cpp$")
            list(APPEND sources "${src}/${name}")
        endif()
    endforeach()
    list(SORT sources)
    set(${out} "${sources}" PARENT_SCOPE)
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND DEFINED EXPECTED)
    tdem_includers_of(now "${SRC}" "${HEADER}")
    string(REPLACE "," ";" expected "${EXPECTED}")
    list(SORT expected)
    if(NOT now STREQUAL expected)
        message(FATAL_ERROR "the sources that include ${HEADER} have changed since cmake ran "
                            "(now: ${now}); re-run cmake so that the extra-law test compiles "
                            "all of them again")
    endif()
    list(LENGTH now count)
    message(STATUS "${count} sources include ${HEADER}, as configured")
endif()
