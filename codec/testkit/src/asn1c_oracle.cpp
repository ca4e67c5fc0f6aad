#include "cpm/testkit/asn1c_oracle.hpp"

#include <cstdlib>
#include <stdexcept>

namespace cpm::testkit {

Asn1cOracle::Asn1cOracle(Api api, const char* root) : api_(api), td_(api.type(root)) {
  if (!td_) throw std::runtime_error(std::string("asn1c oracle has no type ") + root);
}

const Asn1cOracle& Asn1cOracle::get(int version, Cdd cdd) {
  static const Asn1cOracle v2cdd4({cpm_asn1c_v2cdd4_type, cpm_asn1c_v2cdd4_uper_decode, cpm_asn1c_v2cdd4_uper_encode,
                                   cpm_asn1c_v2cdd4_check, cpm_asn1c_v2cdd4_xer_encode, cpm_asn1c_v2cdd4_free},
                                  "CollectivePerceptionMessage");
  if (version == 2 && cdd == Cdd::V2_4_1) return v2cdd4;
  static const Asn1cOracle v1({cpm_asn1c_v1_type, cpm_asn1c_v1_uper_decode, cpm_asn1c_v1_uper_encode,
                               cpm_asn1c_v1_check, cpm_asn1c_v1_xer_encode, cpm_asn1c_v1_free},
                              "CPM");
  static const Asn1cOracle v2({cpm_asn1c_v2_type, cpm_asn1c_v2_uper_decode, cpm_asn1c_v2_uper_encode,
                               cpm_asn1c_v2_check, cpm_asn1c_v2_xer_encode, cpm_asn1c_v2_free},
                              "CollectivePerceptionMessage");
  return version == 1 ? v1 : v2;
}

std::unique_ptr<Asn1cOracle::Value> Asn1cOracle::decode(const Bytes& in) const {
  void* p = nullptr;
  std::size_t consumed = 0;
  if (api_.decode(td_, in.data(), in.size(), &p, &consumed) != 0) return nullptr;
  return std::unique_ptr<Value>(new Value{&api_, td_, p});
}

std::optional<Bytes> Asn1cOracle::reencode(const Bytes& in) const {
  auto v = decode(in);
  if (!v) return std::nullopt;
  std::uint8_t* out = nullptr;
  long n = api_.encode(td_, v->p, &out);
  if (n < 0) return std::nullopt;
  Bytes b(out, out + n);
  std::free(out);
  return b;
}

std::optional<std::string> Asn1cOracle::to_xer(const std::unique_ptr<Value>& v) const {
  if (!v) return std::nullopt;
  char* out = nullptr;
  long n = api_.xer(td_, v->p, &out);
  if (n < 0) return std::nullopt;
  std::string s(out, static_cast<std::size_t>(n));
  std::free(out);
  return s;
}

std::optional<std::string> Asn1cOracle::xer(const Bytes& in) const { return to_xer(decode(in)); }

std::optional<std::string> Asn1cOracle::constraint_error(const Bytes& in) const {
  auto v = decode(in);
  if (!v) return std::string("asn1c cannot decode");
  char buf[512] = {0};
  if (api_.check(td_, v->p, buf, sizeof buf) == 0) return std::nullopt;
  return std::string(buf);
}

const void* Asn1cOracle::type(const char* name) const { return name ? api_.type(name) : td_; }

std::unique_ptr<Asn1cOracle::Value> Asn1cOracle::decode_whole(std::span<const std::uint8_t> in, const void* td,
                                                              std::string* why) const {
  auto fail = [&](const char* what) {
    if (why) *why = what;
    return nullptr;
  };
  if (!td) td = td_;
  void* p = nullptr;
  std::size_t consumed = 0;
  if (api_.decode(td, in.data(), in.size(), &p, &consumed) != 0) return fail("asn1c cannot decode it");
  auto v = std::unique_ptr<Value>(new Value{&api_, td, p});
  if (consumed != in.size()) return fail("asn1c leaves octets after the value");
  char buf[512] = {0};
  if (api_.check(td, v->p, buf, sizeof buf) != 0) {
    if (why) *why = std::string("asn_check_constraints: ") + buf;
    return nullptr;
  }
  return v;
}

std::optional<Bytes> Asn1cOracle::reencode_whole(std::span<const std::uint8_t> in, const void* td,
                                                 std::string* why) const {
  auto v = decode_whole(in, td, why);
  if (!v) return std::nullopt;
  std::uint8_t* out = nullptr;
  long n = api_.encode(v->td, v->p, &out);
  if (n < 0) {
    if (why) *why = "asn1c cannot re-encode it";
    return std::nullopt;
  }
  Bytes b(out, out + n);
  std::free(out);
  return b;
}

std::optional<std::string> Asn1cOracle::xer_whole(std::span<const std::uint8_t> in) const {
  return to_xer(decode_whole(in, td_, nullptr));
}

}  // namespace cpm::testkit
