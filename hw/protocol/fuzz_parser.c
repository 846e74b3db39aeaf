/* libFuzzer target for the frame parser: any byte stream must not crash it, every frame it
 * delivers must have a valid CRC and re-encode to the bytes it came from, and its byte
 * accounting must balance. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "smart_protocol.h"

typedef struct {
  const uint8_t* data;
  size_t size;
  size_t position; /* bytes pushed so far */
} fuzz_context;

static void check_frame(const smart_frame* f, void* context) {
  const fuzz_context* c = (const fuzz_context*)context;
  uint8_t encoded[SMART_MAX_FRAME];
  const size_t n = smart_encode_frame(f->type, f->seq, f->payload, f->length, encoded);
  if (n == 0 || f->length > SMART_MAX_PAYLOAD) abort();
  /* The frame ends at the byte just pushed, or earlier when a rescan found it. */
  if (n > c->position) abort();
  int found = 0;
  for (size_t end = n; end <= c->position && !found; ++end)
    found = memcmp(c->data + end - n, encoded, n) == 0;
  if (!found) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  smart_parser p;
  smart_parser_init(&p);
  fuzz_context c = {data, size, 0};
  for (size_t i = 0; i < size; ++i) {
    c.position = i + 1;
    smart_parser_push(&p, data[i], check_frame, &c);
    if (smart_parser_pending(&p) > SMART_MAX_FRAME) abort();
  }
  if (p.bytes_in != size) abort();
  if (p.bytes_in != p.bytes_framed + p.bytes_dropped + smart_parser_pending(&p)) abort();
  return 0;
}
