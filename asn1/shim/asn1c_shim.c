/* Compiled once per CPM version inside that version's generated set. */
#include <stdlib.h>
#include <string.h>
#include "asn_application.h"
#include "constraints.h"
#include "per_decoder.h"
#include "per_encoder.h"
#include "xer_encoder.h"

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define P(name) CAT(CPM_SHIM_PREFIX, name)
#define VISIBLE __attribute__((visibility("default")))

extern asn_TYPE_descriptor_t* asn_pdu_collection[];

VISIBLE const void* P(type)(const char* name) {
  for (asn_TYPE_descriptor_t** td = asn_pdu_collection; *td; ++td)
    if (strcmp((*td)->name, name) == 0) return *td;
  return NULL;
}

VISIBLE int P(uper_decode)(const void* type, const uint8_t* buf, size_t len, void** value, size_t* consumed_bytes) {
  asn_TYPE_descriptor_t* td = (asn_TYPE_descriptor_t*)type;
  void* v = NULL;
  asn_dec_rval_t rv = uper_decode_complete(NULL, td, &v, buf, len);
  if (rv.code != RC_OK) {
    ASN_STRUCT_FREE(*td, v);
    *value = NULL;
    return -1;
  }
  *value = v;
  *consumed_bytes = rv.consumed;
  return 0;
}

VISIBLE long P(uper_encode)(const void* type, const void* value, uint8_t** out) {
  void* buf = NULL;
  ssize_t n = uper_encode_to_new_buffer((asn_TYPE_descriptor_t*)type, NULL, (void*)value, &buf);
  if (n < 0) {
    free(buf);
    *out = NULL;
    return -1;
  }
  *out = (uint8_t*)buf;
  return (long)n;
}

VISIBLE int P(check)(const void* type, const void* value, char* errbuf, size_t errlen) {
  size_t len = errlen;
  return asn_check_constraints((asn_TYPE_descriptor_t*)type, value, errbuf, &len) == 0 ? 0 : -1;
}

struct text {
  char* p;
  size_t n, cap;
};
static int append(const void* data, size_t size, void* key) {
  struct text* t = (struct text*)key;
  if (t->n + size + 1 > t->cap) {
    size_t cap = (t->cap ? t->cap * 2 : 1024);
    while (cap < t->n + size + 1) cap *= 2;
    char* p = (char*)realloc(t->p, cap);
    if (!p) return -1;
    t->p = p;
    t->cap = cap;
  }
  memcpy(t->p + t->n, data, size);
  t->n += size;
  t->p[t->n] = 0;
  return 0;
}

VISIBLE long P(xer_encode)(const void* type, const void* value, char** out) {
  struct text t = {NULL, 0, 0};
  asn_enc_rval_t er = xer_encode((asn_TYPE_descriptor_t*)type, (void*)value, XER_F_BASIC, append, &t);
  if (er.encoded < 0) {
    free(t.p);
    *out = NULL;
    return -1;
  }
  *out = t.p;
  return (long)t.n;
}

VISIBLE void P(free)(const void* type, void* value) {
  asn_TYPE_descriptor_t* td = (asn_TYPE_descriptor_t*)type;
  ASN_STRUCT_FREE(*td, value);
}
