# The micro-DMA's L3 side and UART RX as the GAP SDK drives them (dma/udma.hpp,
# dma/hyperbus_memories.hpp). Included from tests.cmake; same format.
gap8_test(sdk_hyperflash   EXIT 0       SOURCES sdk_hyperflash.c sdk_isr.S
          ARGS --flash "${CMAKE_CURRENT_LIST_DIR}/../dma/flash.bin" --max-cycles 20000000000)
# An unlock cycle at the wrong address: a fault with the transfer's parameters, the flash unchanged.
gap8_test(sdk_hyperflash_bad EXIT 70    SOURCES sdk_hyperflash_bad.c sdk_isr.S
          STDERR "uDMA HyperBus TX channel: HyperFlash: 0x0055 at word address 0x2ab is not a valid HyperFlash command \\(state: after AA@555\\): SADDR 0x1c[0-9a-f]+, SIZE 2, CFG 0x4, EXT_ADDR 0x01000556")
# UART RX from --uart-in: lines echoed on TX until "quit"; without "quit" the input runs out and the
# pending RX is reported by name.
gap8_test(sdk_uart_echo    EXIT 0       SOURCES sdk_uart_echo.c sdk_isr.S
          ARGS --uart-in "${CMAKE_CURRENT_LIST_DIR}/sdk_uart_echo.in")
gap8_test(sdk_uart_starved EXIT 71      SOURCES sdk_uart_echo.c sdk_isr.S
          ARGS --uart-in "${CMAKE_CURRENT_LIST_DIR}/sdk_uart_starved.in"
          STDERR "deadlock: every core is asleep and no pending transfer can end \\(FC: asleep .*; uDMA UART RX channel \\(SADDR 0x1c[0-9a-f]+, SIZE 1\\) waits for 1 bytes of UART input; [^ ]*sdk_uart_starved.in has 0 left of its 12\\)")
gap8_test(sdk_uart_poll    EXIT 71      SOURCES sdk_uart_poll.c ARGS --poll-limit-ms 2
          STDERR "stuck polling: core FC at PC 0x1c[0-9a-f]+ reads uDMA register UART_RX_CFG \\(0x1a102208\\) = 0x00000010, unchanged for 2.0[0-9]+ ms")
