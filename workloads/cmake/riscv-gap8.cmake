# CMake toolchain file: bare-metal RV32IMC programs for the GAP8 fabric controller,
# built with Debian's riscv64-unknown-elf-gcc and picolibc.
#
#   cmake -S workloads -B build-wl -DCMAKE_TOOLCHAIN_FILE=$PWD/workloads/cmake/riscv-gap8.cmake
#
# Notes on the flags:
#  * -march=rv32imc -mabi=ilp32 selects the rv32im/ilp32 multilib of libgcc and
#    picolibc (Debian ships no rv32imc one; rv32im code is a subset of RV32IMC).
#  * -misa-spec=2.2: GCC 12 defaults to ISA spec 20191213, in which csrr/csrw and
#    fence.i need _zicsr/_zifencei in -march; adding those to -march breaks the
#    multilib match (it falls back to rv64).  ISA spec 2.2 keeps them in "i".
#  * --specs=picolibc.specs (in the C/ASM flags, which CMake also passes when
#    linking) gives the include path, -lc/-lgcc and the TLS model;
#    -nostartfiles drops picolibc's crt0 (we use workloads/runtime/crt0.S);
#    the explicit -T overrides picolibc.ld.
#  * -O2 -g are part of CMAKE_C_FLAGS; leave CMAKE_BUILD_TYPE empty so the
#    instruction streams (and benchmark instruction counts) stay as they are
#    (a Release build type would append -O3).

set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv32)

set(GAP8_CROSS_PREFIX "riscv64-unknown-elf-" CACHE STRING "Prefix of the RISC-V cross tools")

set(CMAKE_C_COMPILER   "${GAP8_CROSS_PREFIX}gcc")
set(CMAKE_ASM_COMPILER "${GAP8_CROSS_PREFIX}gcc")
set(CMAKE_AR           "${GAP8_CROSS_PREFIX}ar"      CACHE FILEPATH "")
set(CMAKE_RANLIB       "${GAP8_CROSS_PREFIX}ranlib"  CACHE FILEPATH "")
set(CMAKE_OBJDUMP      "${GAP8_CROSS_PREFIX}objdump" CACHE FILEPATH "")
set(CMAKE_OBJCOPY      "${GAP8_CROSS_PREFIX}objcopy" CACHE FILEPATH "")
set(CMAKE_SIZE         "${GAP8_CROSS_PREFIX}size"    CACHE FILEPATH "")

# Compiler checks must not try to link a program (no crt0/linker script yet).
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(GAP8_ARCH_FLAGS "-march=rv32imc -misa-spec=2.2 -mabi=ilp32")
set(GAP8_LINKER_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/../runtime/gap8.ld")
get_filename_component(GAP8_LINKER_SCRIPT "${GAP8_LINKER_SCRIPT}" ABSOLUTE)

set(CMAKE_C_FLAGS_INIT
    "${GAP8_ARCH_FLAGS} --specs=picolibc.specs -O2 -g -Wall -Wextra -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${GAP8_ARCH_FLAGS} --specs=picolibc.specs -g")
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${GAP8_ARCH_FLAGS} -nostartfiles -static -T${GAP8_LINKER_SCRIPT} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
