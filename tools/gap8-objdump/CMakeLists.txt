# gap8sim-objdump: an ELF's executable sections in GAP8's assembly syntax (see main.cpp).
add_executable(gap8sim-objdump main.cpp)
target_link_libraries(gap8sim-objdump PRIVATE libgap8sim PkgConfig::LIBELF gap8sim_warnings)
install(TARGETS gap8sim-objdump RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Test: the listing of a GAP8 program agrees word for word with the cross toolchain's objdump, and
# the Xpulpv2 instructions print under their GAP8 mnemonics (compare_objdump.cmake).
if(GAP8SIM_BUILD_TESTS AND GAP8SIM_HAVE_WORKLOADS)
  find_program(GAP8SIM_CROSS_OBJDUMP riscv64-unknown-elf-objdump)
  if(GAP8SIM_CROSS_OBJDUMP)
    # PATTERNS: regular expressions, separated by "@@", that must each match a line of the listing.
    add_test(NAME objdump.xpulp_matmul
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:gap8sim-objdump> -DOBJDUMP=${GAP8SIM_CROSS_OBJDUMP}
              -DELF=${GAP8SIM_WORKLOADS_DIR}/tests/xpulp_matmul.elf
              "-DPATTERNS=\tlp\\.setup\tx0,x[0-9]+,@@\tp\\.lw\tx[0-9]+,4\\(x[0-9]+!\\)@@\tpv\\.sdotusp\\.b\tx[0-9]+,x[0-9]+,x[0-9]+"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_objdump.cmake)
    add_test(NAME objdump.xpulp_hwloop
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:gap8sim-objdump> -DOBJDUMP=${GAP8SIM_CROSS_OBJDUMP}
              -DELF=${GAP8SIM_WORKLOADS_DIR}/tests/xpulp_hwloop.elf
              "-DPATTERNS=\tlp\\.setupi\tx1,4095,1c[0-9a-f]+\n@@\tlp\\.setup\tx0,x[0-9]+,1c[0-9a-f]+\n@@\tlp\\.counti\tx0,9\n@@\tlp\\.starti\tx0,1c[0-9a-f]+\n@@\tlp\\.endi\tx0,1c[0-9a-f]+\n@@\tlp\\.count\tx1,x[0-9]+\n@@\tpv\\.sdotsp\\.b\tx[0-9]+,x[0-9]+,x[0-9]+\n"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_objdump.cmake)
  endif()
endif()
