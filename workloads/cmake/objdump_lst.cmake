# Invoked as a POST_BUILD step by gap8_program():
#   cmake -DOBJDUMP=<objdump> -DELF=<prog.elf> -DLST=<prog.lst> -P objdump_lst.cmake
execute_process(COMMAND "${OBJDUMP}" -d "${ELF}"
                OUTPUT_FILE "${LST}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "objdump -d ${ELF} failed (${rc})")
endif()
