# Firmware for the ATmega128 at 16 MHz, built with avr-gcc as part of the normal build.
# Outputs smart_head_fw.elf (for simavr) and smart_head_fw.hex (for avrdude); prints avr-size.
find_program(AVR_GCC avr-gcc REQUIRED)
find_program(AVR_OBJCOPY avr-objcopy REQUIRED)
find_program(AVR_SIZE avr-size REQUIRED)
set(SMART_FW_BAUD 57600 CACHE STRING "Firmware UART (ZigBee link) baud rate")

set(SMART_FW_ELF ${CMAKE_CURRENT_BINARY_DIR}/smart_head_fw.elf CACHE INTERNAL "")
set(SMART_FW_HEX ${CMAKE_CURRENT_BINARY_DIR}/smart_head_fw.hex)
set(SMART_FW_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/main.c
  ${CMAKE_CURRENT_SOURCE_DIR}/control.c
  ${CMAKE_CURRENT_SOURCE_DIR}/encoders.c
  ${CMAKE_CURRENT_SOURCE_DIR}/motors.c
  ${CMAKE_CURRENT_SOURCE_DIR}/uart.c
  ${SMART_SOURCE_DIR}/hw/protocol/smart_protocol.c)
file(GLOB SMART_FW_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${SMART_SOURCE_DIR}/hw/protocol/*.h)
set(SMART_FW_FLAGS -mmcu=atmega128 -DF_CPU=16000000UL -DSMART_FW_BAUD=${SMART_FW_BAUD}UL
    -Os -std=gnu99 -Wall -Wextra -Werror -ffunction-sections -fdata-sections
    -I${CMAKE_CURRENT_SOURCE_DIR} -I${SMART_SOURCE_DIR}/hw/protocol -I${SMART_HEAD_CONSTANTS_DIR}
    -I/usr/include/simavr/avr)

add_custom_command(
  OUTPUT ${SMART_FW_ELF} ${SMART_FW_HEX}
  COMMAND ${AVR_GCC} ${SMART_FW_FLAGS} -Wl,--gc-sections -Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000 -o ${SMART_FW_ELF} ${SMART_FW_SOURCES}
  COMMAND ${AVR_OBJCOPY} -O ihex -j .text -j .data ${SMART_FW_ELF} ${SMART_FW_HEX}
  COMMAND ${AVR_SIZE} --format=avr --mcu=atmega128 ${SMART_FW_ELF}
  DEPENDS ${SMART_FW_SOURCES} ${SMART_FW_HEADERS} ${SMART_HEAD_CONSTANTS_H}
  COMMENT "avr-gcc: ATmega128 firmware smart_head_fw.elf (baud ${SMART_FW_BAUD})"
  VERBATIM)
add_custom_target(smart_firmware ALL DEPENDS ${SMART_FW_ELF} ${SMART_FW_HEX})
