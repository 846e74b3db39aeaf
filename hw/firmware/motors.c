/* Timer1 (OC1A..C) and Timer3 (OC3A) in fast PWM mode 14, TOP = ICR = 799: 20 kHz at 16 MHz,
 * above hearing and fast against the motors' electrical time constant. */
#include "motors.h"

#include <avr/io.h>
#include <util/atomic.h>

#include "smart_board.h"

void motors_init(void) {
  PORTC &= (uint8_t)~0x0Fu;
  DDRC |= 0x0Fu;
  DDRB |= _BV(PB5) | _BV(PB6) | _BV(PB7);
  DDRE |= _BV(PE3);
  OCR1A = OCR1B = OCR1C = 0;
  OCR3A = 0;
  ICR1 = SMART_BOARD_PWM_TOP;
  ICR3 = SMART_BOARD_PWM_TOP;
  TCCR1A = _BV(COM1A1) | _BV(COM1B1) | _BV(COM1C1) | _BV(WGM11);
  TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS10);
  TCCR3A = _BV(COM3A1) | _BV(WGM31);
  TCCR3B = _BV(WGM33) | _BV(WGM32) | _BV(CS30);
}

void motors_drive(uint8_t joint, int16_t duty) {
  const uint8_t forward = duty >= 0;
  uint16_t magnitude = (uint16_t)(forward ? duty : -duty);
  if (magnitude > SMART_BOARD_PWM_TOP) magnitude = SMART_BOARD_PWM_TOP;
  if (forward)
    PORTC |= (uint8_t)_BV(joint);
  else
    PORTC &= (uint8_t)~_BV(joint);
  switch (joint) {
    case 0:
      OCR1A = magnitude;
      break;
    case 1:
      OCR1B = magnitude;
      break;
    case 2:
      OCR1C = magnitude;
      break;
    default:
      OCR3A = magnitude;
      break;
  }
}

/* One joint at a time with interrupts off: the 16-bit OCRn writes share the TEMP register with
 * the control tick's, and a lock over all four would hold the encoders' interrupts too long. */
void motors_off(void) {
  for (uint8_t j = 0; j < 4; ++j) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { motors_drive(j, 0); }
  }
}
