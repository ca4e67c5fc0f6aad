// The asn1c-generated codec as an independent second implementation, behind
// RAII (asn1c types stay inside the shim). Tests and fuzz targets only.
#pragma once
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "asn1c_shim.h"
#include "cpm/codec.hpp"
#include "cpm/model_support.hpp"

namespace cpm::testkit {

class Asn1cOracle {
 public:
  /// version 1: root CPM; version 2: root CollectivePerceptionMessage, compiled
  /// against CDD 3.1 or (cdd 2.4.1) against CDD 4.x. The v2 schema is patched
  /// with the extension bit on cpmContainers (as written).
  static const Asn1cOracle& get(int version, Cdd cdd = Cdd::V2_1_1);

  /// asn1c decode + re-encode; nullopt when asn1c cannot decode the bytes.
  std::optional<Bytes> reencode(const Bytes& in) const;
  /// asn1c's X.693 XER of the bytes; nullopt when it cannot decode them.
  std::optional<std::string> xer(const Bytes& in) const;
  /// asn_check_constraints message, empty when the value satisfies them.
  std::optional<std::string> constraint_error(const Bytes& in) const;

  /// A top-level type of this set by its ASN.1 name (e.g. "PerceivedObjectContainer"
  /// for a v2 containerData), or null; the root when name is null.
  const void* type(const char* name = nullptr) const;
  /// What asn1c accepts as a complete encoding of `type` (default: the root): it
  /// decodes, uses every octet (uper_decode_complete itself ignores octets after the
  /// value), meets asn_check_constraints and re-encodes. Then the re-encoding; else
  /// nullopt, with the step that failed in *why.
  std::optional<Bytes> reencode_whole(std::span<const std::uint8_t> in, const void* type = nullptr,
                                      std::string* why = nullptr) const;
  /// asn1c's XER of a value that reencode_whole() accepts (nullopt otherwise).
  std::optional<std::string> xer_whole(std::span<const std::uint8_t> in) const;

 private:
  struct Api {
    const void* (*type)(const char*);
    int (*decode)(const void*, const std::uint8_t*, std::size_t, void**, std::size_t*);
    long (*encode)(const void*, const void*, std::uint8_t**);
    int (*check)(const void*, const void*, char*, std::size_t);
    long (*xer)(const void*, const void*, char**);
    void (*free)(const void*, void*);
  };
  struct Value {  // owns one decoded asn1c structure
    const Api* api;
    const void* td;
    void* p;
    ~Value() {
      if (p) api->free(td, p);
    }
  };
  Asn1cOracle(Api api, const char* root);
  std::unique_ptr<Value> decode(const Bytes& in) const;
  std::unique_ptr<Value> decode_whole(std::span<const std::uint8_t> in, const void* td, std::string* why) const;
  std::optional<std::string> to_xer(const std::unique_ptr<Value>& v) const;  // (of the root type)
  Api api_;
  const void* td_;
};

}  // namespace cpm::testkit
