# Every function the FE kernels of one SIMD target define for the linker
# must lie in that target's namespace (subsystems/fe/kernels.h): an inline
# function of a library (Eigen, the standard library) compiled there with the
# target's instructions would be one weak symbol shared with the rest of the
# program, and the linker may keep the AVX-512 copy for every caller, which
# then dies with an illegal instruction on a processor without AVX-512.
# Arguments: -DNM=<nm> -DTARGETS="avx512;avx2;sse2" -DOBJECTS="<object per target>"
# -DBASELINE=<target that also defines the scalar references>.
list(LENGTH TARGETS count)
list(LENGTH OBJECTS objects)
if(NOT count EQUAL objects OR count EQUAL 0)
  message(FATAL_ERROR "check_kernel_symbols: ${count} targets for ${objects} objects")
endif()
math(EXPR last "${count} - 1")
set(failed FALSE)
foreach(i RANGE ${last})
  list(GET TARGETS ${i} target)
  list(GET OBJECTS ${i} object)
  execute_process(COMMAND ${NM} -C --defined-only ${object} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_kernel_symbols: ${NM} failed on ${object}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  set(own 0)
  foreach(line IN LISTS lines)
    # "<address> <type> <name>"; global and weak symbols have an upper-case
    # type, or u, v, w.
    if(NOT line MATCHES "^[0-9a-f]+ ([A-Zuvw]) (.*)$")
      continue()
    endif()
    set(name "${CMAKE_MATCH_2}")
    if(name MATCHES "catapult::fe::${target}::")
      # A template's name starts with its return type: in the namespace
      # either way, but nothing outside it may precede the first "(".
      string(FIND "${name}" "(" paren)
      string(FIND "${name}" "catapult::fe::${target}::" at)
      if(paren EQUAL -1 OR at LESS paren)
        math(EXPR own "${own} + 1")
        continue()
      endif()
    endif()
    if(target STREQUAL BASELINE AND name MATCHES "^catapult::fe::detail::(hex8Reference|membraneReference)\\(")
      continue()
    endif()
    # The compiler's pointer to the C++ personality routine (emitted where
    # code has unwind tables, as under the sanitizers): data, the same in
    # every object, no instructions of any target.
    if(name STREQUAL "DW.ref.__gxx_personality_v0")
      continue()
    endif()
    message(SEND_ERROR "${target} kernels define a symbol outside catapult::fe::${target}: ${name}")
    set(failed TRUE)
  endforeach()
  if(own EQUAL 0)
    message(SEND_ERROR "${target} kernels (${object}) define nothing in catapult::fe::${target}")
    set(failed TRUE)
  endif()
  message(STATUS "${target}: ${own} symbols, all in catapult::fe::${target}")
endforeach()
if(failed)
  message(FATAL_ERROR "check_kernel_symbols: kernels share symbols across targets")
endif()
