# Fails when code outside a model variant's folder (core/solver/variants/<name>/) compares a
# phase number: what a phase means is the variant's; everyone else reads the facts each
# frame publishes (FrameData::walking(), cycleEnd, LegFrame::stance, footStrike, footOff) and
# the model's cycle (GaitModel::cycle()). Caught: `x.state == 6`, `state != 0`,
# `3 == f.state`, `switch (frame.state)` and `previousState == 1` in core/, vtk_views/ and
# app/ (tests are free to know the seed they test).
# Usage: cmake -DROOT=<tree> -P check_phase_numbers.cmake
if(NOT ROOT)
  message(FATAL_ERROR "check_phase_numbers.cmake: pass -DROOT=<source tree>")
endif()

set(ops "(==|!=|<=|>=|<|>)")
# A phase number: an expression naming a state (`f.state`, `frames[i].state`, `state`,
# `previousState`, `state()`), compared with an integer literal, either way round.
set(patterns
  "[A-Za-z_]*[sS]tate(\\(\\))?[ \t]*${ops}[ \t]*-?[0-9]"
  "[^A-Za-z0-9_.][0-9]+[ \t]*${ops}[ \t]*[A-Za-z_][]A-Za-z0-9_.>[-]*[sS]tate([^A-Za-z0-9_]|$)"
  "switch[ \t]*\\([^)]*[sS]tate[ \t]*\\)")

set(violations "")
file(GLOB_RECURSE sources "${ROOT}/core/*.h" "${ROOT}/core/*.cpp" "${ROOT}/vtk_views/*.h"
     "${ROOT}/vtk_views/*.cpp" "${ROOT}/app/*.h" "${ROOT}/app/*.cpp")
foreach(source IN LISTS sources)
  file(RELATIVE_PATH relative "${ROOT}" "${source}")
  if(relative MATCHES "^core/solver/variants/")
    continue()
  endif()
  file(STRINGS "${source}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*//")
      continue() # a comment may say what the seed's states are
    endif()
    foreach(pattern IN LISTS patterns)
      if(line MATCHES "${pattern}")
        string(STRIP "${line}" shown)
        string(APPEND violations "  ${relative}: ${shown}\n")
        break()
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "phase numbers compared outside a model variant (read the frame's "
                      "facts or the model's cycle instead):\n${violations}")
endif()
message(STATUS "phase numbers: none compared outside core/solver/variants/ in ${ROOT}")
