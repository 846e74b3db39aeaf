/* USART0 at SMART_FW_BAUD (8N1), rings of 128 bytes each way. The transmitter stays enabled:
 * only the UDRE interrupt is switched, because toggling TXEN hangs simavr 1.6 (PLATFORM-NOTES). */
#include "uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#ifndef SMART_FW_BAUD
#define SMART_FW_BAUD 57600UL
#endif
#define BAUD SMART_FW_BAUD
#include <util/setbaud.h>

#define RING_SIZE 128u /* a power of two: indices wrap by masking */
#define RING_MASK (RING_SIZE - 1u)

static volatile uint8_t rx_ring[RING_SIZE], tx_ring[RING_SIZE];
static volatile uint8_t rx_head, rx_tail, tx_head, tx_tail;
static volatile uint16_t rx_overruns;

void uart_init(void) {
  /* U2X and the frame format before the baud divisor: simavr 1.6 computes a byte's time when
   * UBRR0L is written and not again, so with U2X set afterwards it ran the link at half the
   * baud rate (the hardware does not care about the order). */
#if USE_2X
  UCSR0A = _BV(U2X0);
#else
  UCSR0A = 0;
#endif
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
  UBRR0H = UBRRH_VALUE;
  UBRR0L = UBRRL_VALUE;
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

ISR(USART0_RX_vect) {
  const uint8_t byte = UDR0;
  const uint8_t next = (uint8_t)((rx_head + 1u) & RING_MASK);
  if (next == rx_tail) {
    rx_overruns++;
    return;
  }
  rx_ring[rx_head] = byte;
  rx_head = next;
}

ISR(USART0_UDRE_vect) {
  if (tx_tail == tx_head) {
    UCSR0B &= (uint8_t)~_BV(UDRIE0);
    return;
  }
  UDR0 = tx_ring[tx_tail];
  tx_tail = (uint8_t)((tx_tail + 1u) & RING_MASK);
}

/* Single producer, single consumer: the interrupt moves only rx_head, this only rx_tail, and
 * both are single bytes, so no interrupt lock is needed (locks here cost encoder edges). */
uint8_t uart_read(uint8_t* byte) {
  const uint8_t tail = rx_tail;
  if (tail == rx_head) return 0;
  *byte = rx_ring[tail];
  rx_tail = (uint8_t)((tail + 1u) & RING_MASK);
  return 1;
}

uint8_t uart_read_pending(void) { return rx_tail != rx_head; }

uint8_t uart_write(const uint8_t* bytes, uint8_t count) {
  uint8_t head = tx_head;
  const uint8_t used = (uint8_t)((head - tx_tail) & RING_MASK);
  if ((uint16_t)used + count > RING_SIZE - 1u) return 0;
  for (uint8_t i = 0; i < count; ++i) {
    tx_ring[head] = bytes[i];
    head = (uint8_t)((head + 1u) & RING_MASK);
  }
  tx_head = head; /* publish the bytes only once they are all in the ring */
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { UCSR0B |= _BV(UDRIE0); } /* the ISR also writes UCSR0B */
  return 1;
}

uint16_t uart_overruns(void) {
  uint16_t n;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { n = rx_overruns; }
  return n;
}
