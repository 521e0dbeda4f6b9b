# Checks gap8sim-objdump against the cross toolchain's objdump on one ELF:
#   cmake -DTOOL=gap8sim-objdump -DOBJDUMP=riscv64-unknown-elf-objdump -DELF=prog.elf
#         [-DPATTERNS="regex@@regex..."] -P compare_objdump.cmake
# 1. Both list the same (address, word) pairs: same instruction boundaries and the same 16- or
#    32-bit words (objdump -d -z, so runs of zeros are listed too).
# 2. Each regular expression in PATTERNS matches somewhere in gap8sim-objdump's listing (the GAP8
#    mnemonics, which the standard objdump cannot print).
execute_process(COMMAND ${TOOL} ${ELF} OUTPUT_VARIABLE ours ERROR_VARIABLE ours_err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${TOOL} ${ELF} failed (${rc}): ${ours_err}")
endif()
execute_process(COMMAND ${OBJDUMP} -d -z ${ELF} OUTPUT_VARIABLE theirs RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OBJDUMP} -d -z ${ELF} failed (${rc})")
endif()

# "addr:<TAB>word" at the start of each instruction line, as "addr word".
function(pairs text out)
  string(REGEX MATCHALL "\n *[0-9a-f]+:\t[0-9a-f]+" found "${text}")
  set(result)
  foreach(item IN LISTS found)
    string(REGEX REPLACE "^\n *([0-9a-f]+):\t([0-9a-f]+)$" "\\1 \\2" item "${item}")
    list(APPEND result "${item}")
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()
pairs("${ours}" ours_pairs)
pairs("${theirs}" theirs_pairs)
list(LENGTH ours_pairs n_ours)
list(LENGTH theirs_pairs n_theirs)
if(n_ours EQUAL 0)
  message(FATAL_ERROR "no instruction lines in the output of ${TOOL}:\n${ours}")
endif()
if(NOT ours_pairs STREQUAL theirs_pairs)
  # Name the first difference.
  set(i 0)
  foreach(item IN LISTS ours_pairs)
    list(GET theirs_pairs ${i} other)
    if(NOT item STREQUAL other)
      message(FATAL_ERROR "line ${i}: gap8sim-objdump has '${item}', objdump has '${other}' "
                          "(${n_ours} and ${n_theirs} instructions)")
    endif()
    math(EXPR i "${i} + 1")
    if(i EQUAL n_theirs)
      break()
    endif()
  endforeach()
  message(FATAL_ERROR "gap8sim-objdump lists ${n_ours} instructions, objdump ${n_theirs}")
endif()

string(REPLACE "@@" ";" patterns "${PATTERNS}")
foreach(re IN LISTS patterns)
  if(NOT ours MATCHES "${re}")
    message(FATAL_ERROR "no line of the listing matches '${re}'")
  endif()
endforeach()
message(STATUS "${n_ours} instructions agree with objdump; ${ELF}")
