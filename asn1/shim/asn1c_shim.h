/* The only entry points of an asn1c-generated set that stay visible after
 * symbol isolation (cmake/EtsiAsn1.cmake). One copy per CPM version, named
 * cpm_asn1c_v1_*, cpm_asn1c_v2_* and cpm_asn1c_v2cdd4_*. Types are opaque on purpose: no asn1c
 * type crosses this boundary. Used by tests and tools as an independent
 * second implementation (oracle) and for the build-time checks. */
#ifndef CPM_ASN1C_SHIM_H
#define CPM_ASN1C_SHIM_H
#include <stddef.h>
#include <stdint.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CPM_SHIM_DECLARE(P)                                                                                   \
  /* Descriptor of a top-level type by its ASN.1 name, or NULL. */                                            \
  const void* P##type(const char* name);                                                                      \
  /* UPER-decodes a complete PDU. 0: ok, *value set, *consumed_bytes set; -1: failure. */                     \
  int P##uper_decode(const void* type, const uint8_t* buf, size_t len, void** value, size_t* consumed_bytes); \
  /* UPER-encodes; returns the byte count and a malloc'd buffer in *out, or -1. */                            \
  long P##uper_encode(const void* type, const void* value, uint8_t** out);                                    \
  /* asn_check_constraints; 0 ok, else -1 with a message in errbuf. */                                        \
  int P##check(const void* type, const void* value, char* errbuf, size_t errlen);                             \
  /* X.693 basic XER; returns the length and a malloc'd text in *out, or -1. */                               \
  long P##xer_encode(const void* type, const void* value, char** out);                                        \
  void P##free(const void* type, void* value);

CPM_SHIM_DECLARE(cpm_asn1c_v1_)
CPM_SHIM_DECLARE(cpm_asn1c_v2_)
CPM_SHIM_DECLARE(cpm_asn1c_v2cdd4_)

#ifdef __cplusplus
}
#endif
#endif
