/* Prints the byte-level examples of docs/PROTOCOL.md, made by the real encoder (so the spec
 * cannot drift from the code: tests/hw checks that the document contains this output). */
#include <stdio.h>

#include "smart_protocol.h"

static void print_frame(const char* title, uint8_t type, uint8_t seq, const uint8_t* payload,
                        uint8_t length) {
  uint8_t frame[SMART_MAX_FRAME];
  const size_t n = smart_encode_frame(type, seq, payload, length, frame);
  printf("%s (%u bytes):\n\n    ", title, (unsigned)n);
  for (size_t i = 0; i < n; ++i)
    printf("%02X%s", frame[i], (i + 1 == n) ? "\n\n" : ((i + 1) % 16 == 0 ? "\n    " : " "));
}

int main(void) {
  const uint8_t check[] = "123456789";
  printf("CRC-16/CCITT-FALSE of the ASCII bytes \"123456789\": 0x%04X\n\n", smart_crc16(check, 9));
  print_frame("PING, seq 1", SMART_MSG_PING, 1, NULL, 0);
  const smart_pong pong = {
      SMART_STATUS_OK, SMART_PROTOCOL_VERSION, SMART_FIRMWARE_VERSION, SMART_JOINTS, 100000, 57600};
  uint8_t payload[SMART_MAX_PAYLOAD];
  print_frame(
      "its reply: status 0, protocol 2, firmware 1.0, 4 joints, 100000 counts/rev, 57600 baud",
      SMART_MSG_PING | SMART_REPLY, 1, payload, smart_pack_pong(&pong, payload));
  const smart_targets targets = {{4000, -2500, 5000, -5000}};
  print_frame("SET_TARGETS 4000, -2500, 5000, -5000 counts, seq 2", SMART_MSG_SET_TARGETS, 2,
              payload, smart_pack_targets(&targets, payload));
  const smart_ack ack = {SMART_STATUS_OK, 0};
  print_frame("its reply: accepted", SMART_MSG_SET_TARGETS | SMART_REPLY, 2, payload,
              smart_pack_ack(&ack, payload));
  const smart_targets beyond = {{30000, 0, 0, 0}};
  print_frame("SET_TARGETS with neck_pan at 30000 (beyond 25000), seq 3", SMART_MSG_SET_TARGETS, 3,
              payload, smart_pack_targets(&beyond, payload));
  const smart_ack refused = {SMART_STATUS_BEYOND_LIMIT, 0x01};
  print_frame("its reply: status 2 (beyond limit), joint mask 0x01",
              SMART_MSG_SET_TARGETS | SMART_REPLY, 3, payload, smart_pack_ack(&refused, payload));
  print_frame("READ_STATE, seq 4", SMART_MSG_READ_STATE, 4, NULL, 0);
  smart_state s = {0};
  s.uptime_ms = 1234;
  s.position[0] = 3998;
  s.position[1] = -2500;
  s.position[2] = 5001;
  s.position[3] = -5000;
  s.velocity[0] = 100;
  s.target[0] = 4000;
  s.target[1] = -2500;
  s.target[2] = 5000;
  s.target[3] = -5000;
  s.fault_flags = 0;
  s.tilt_adc = 535;
  s.rx_bad_frames = 2;
  print_frame(
      "its reply: uptime 1234 ms, positions 3998 -2500 5001 -5000, velocities 100 0 0 0, "
      "targets as sent, no faults, tilt ADC 535, 2 bad frames",
      SMART_MSG_READ_STATE | SMART_REPLY, 4, payload, smart_pack_state(&s, payload));
  print_frame("HOME, seq 5", SMART_MSG_HOME, 5, NULL, 0);
  const smart_targets here = {{0, 1432, 0, 0}};
  print_frame("CALIBRATE: the joints are now at 0, 1432, 0, 0 counts, seq 6", SMART_MSG_CALIBRATE,
              6, payload, smart_pack_targets(&here, payload));
  print_frame("STOP, seq 7", SMART_MSG_STOP, 7, NULL, 0);
  print_frame("MOVE 4000, -2500, 5000, -5000 counts, seq 8", SMART_MSG_MOVE, 8, payload,
              smart_pack_targets(&targets, payload));
  smart_motion m = {0};
  m.uptime_ms = 1250;
  m.position[0] = 3998;
  m.position[1] = -2500;
  m.position[2] = 5001;
  m.position[3] = -5000;
  m.velocity[0] = 100;
  m.tilt_adc = 535;
  print_frame(
      "its reply: accepted, uptime 1250 ms, positions 3998 -2500 5001 -5000, velocities "
      "100 0 0 0, no faults, tilt ADC 535",
      SMART_MSG_MOVE | SMART_REPLY, 8, payload, smart_pack_motion(&m, payload));
  return 0;
}
