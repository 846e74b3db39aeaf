/* USART0 link to the ZigBee module: interrupt-driven byte rings for receive and transmit.
 * In: bytes from the pin RXD0. Out: bytes queued for TXD0. */
#ifndef SMART_FW_UART_H
#define SMART_FW_UART_H

#include <stdint.h>

void uart_init(void);
/* Takes one received byte; returns 0 when none is waiting. */
uint8_t uart_read(uint8_t* byte);
/* 1 when received bytes are waiting (call with interrupts off before sleeping). */
uint8_t uart_read_pending(void);
/* Queues bytes for sending; returns 0 (and queues nothing) when they do not fit. */
uint8_t uart_write(const uint8_t* bytes, uint8_t count);
/* Received bytes lost because the ring was full (wraps). */
uint16_t uart_overruns(void);

#endif
