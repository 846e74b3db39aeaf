/* x2 quadrature decoding: an interrupt on each edge of channel A only, B's level for the
 * direction, the count steps by 2; B's level when the counts are read gives the low bit, so the
 * resolution stays one count at half the interrupts of x4. Eyes' A on INT4/INT6 (any edge),
 * neck's A on INT0/INT2, whose edge sense is flipped after every edge (no any-edge mode there).
 * B's pins (INT1/3/5/7) are plain inputs: their interrupts stay masked. */
#include "encoders.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

/* Channel phases 00, 10, 11, 01 (A leads B going forward, A = bit 1 here). After an edge of A,
 * A != B means forward. pairs_ = 2 ceil(count / 2) counts the A edges; count = pairs_ - (A ^ B),
 * with A as the last interrupt saw it (an edge still waiting for its interrupt is not counted
 * yet) and B as it is now (B's edges have no interrupt: they only flip the low bit). */
static volatile int32_t pairs_[4];
static volatile uint8_t a_[4], b_[4]; /* levels (0/1) at the last A interrupt */
static volatile uint8_t error_;

/* Joint j has A on bit 2j and B on bit 2j+1 of its port: PIND for the neck (j = 0, 1), PINE for
 * the eyes (j = 2, 3). */
#define A_OF(pins, j) ((uint8_t)(((pins) & (uint8_t)(1u << (2u * (j)))) != 0))
#define B_OF(pins, j) ((uint8_t)(((pins) & (uint8_t)(2u << (2u * (j)))) != 0))

/* An interrupt that finds A at its previous level saw an even number of A edges: jitter on an
 * edge (B unchanged: nothing moved on), or, when B changed as well, two A edges with motion
 * between them in one service: the count is ambiguous by 4, which is reported. */
static inline __attribute__((always_inline)) void a_edge(uint8_t j, uint8_t pins) {
  const uint8_t a = A_OF(pins, j), b = B_OF(pins, j);
  if (a != a_[j]) {
    if (a != b)
      pairs_[j] += 2;
    else
      pairs_[j] -= 2;
    a_[j] = a;
  } else if (b != b_[j]) {
    error_ = 1;
  }
  b_[j] = b;
}

/* INT0/INT2: decode, then arm the edge opposite to A's level (ISCn1:0 = 10 falling, 11 rising).
 * Re-read after arming so that an edge between the read and the arming is not lost. */
static inline __attribute__((always_inline)) void neck_edge(uint8_t j, uint8_t pin) {
  for (;;) {
    const uint8_t pins = PIND;
    a_edge(j, pins);
    const uint8_t level = (uint8_t)(pins & _BV(pin));
    const uint8_t falling = (uint8_t)(2u << (2u * pin)), rising = (uint8_t)(3u << (2u * pin));
    EICRA = (uint8_t)((EICRA & (uint8_t)~rising) | (level ? falling : rising));
    EIFR = _BV(pin); /* changing the sense may set the flag */
    if ((uint8_t)(PIND & _BV(pin)) == level) break;
  }
}

ISR(INT0_vect) { neck_edge(0, 0); }
ISR(INT2_vect) { neck_edge(1, 2); }
ISR(INT4_vect) { a_edge(2, PINE); }
ISR(INT6_vect) { a_edge(3, PINE); }

static uint8_t pins_of(uint8_t j) { return j < 2 ? PIND : PINE; }

void encoders_init(void) {
  DDRD &= (uint8_t)~0x0Fu; /* PD0..3 inputs */
  DDRE &= (uint8_t)~0xF0u; /* PE4..7 inputs */
  for (uint8_t j = 0; j < 4; ++j) {
    const uint8_t pins = pins_of(j);
    a_[j] = A_OF(pins, j);
    b_[j] = B_OF(pins, j);
    pairs_[j] = a_[j] ^ b_[j]; /* count 0 */
  }
  const uint8_t pd = PIND;
  EICRA = (uint8_t)(((pd & _BV(0)) ? 2u : 3u) | (((pd & _BV(2)) ? 2u : 3u) << 4));
  EICRB = 0x11u; /* ISC4 = ISC6 = 01: any edge; INT5/INT7 (B) unused */
  EIFR = 0xFFu;
  EIMSK = _BV(INT0) | _BV(INT2) | _BV(INT4) | _BV(INT6);
}

/* One joint per interrupt lock: each lock delays the A interrupts of all joints. */
void encoders_read(int32_t counts[4]) {
  for (uint8_t j = 0; j < 4; ++j) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { counts[j] = pairs_[j] - (a_[j] ^ B_OF(pins_of(j), j)); }
  }
}

void encoders_set_joint(uint8_t j, int32_t count) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { pairs_[j] = count + (a_[j] ^ B_OF(pins_of(j), j)); }
}

uint8_t encoders_take_error(void) {
  uint8_t e;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    e = error_;
    error_ = 0;
  }
  return e;
}
