// Random messages of either CPM version, generated from the compile-time
// schema, so that every optional member, CHOICE alternative, enumerator,
// extension and SIZE bound is reached without a hand-written generator per
// type. Used by the RapidCheck properties and by cpm-random-corpus.
#pragma once
#include <algorithm>
#include <cstdint>
#include <random>

#include "cpm/codec.hpp"
#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "uper.hpp"

namespace cpm::testkit {

struct GenConfig {
  /// Values that an older/newer schema would produce: unknown extension
  /// additions, alternatives, enumerators, open-type ids (asn1c 0.9.28 drops
  /// unknown extensions, so oracle comparisons switch this off).
  bool unknown_extensions = true;
  /// Sizes and values beyond an extensible constraint's root.
  bool extension_values = true;
  /// Probability that an OPTIONAL member is present.
  double optional_probability = 0.5;
  /// Upper bound used for large SIZE constraints (keeps messages small).
  std::size_t max_list = 6;
  /// A SIZE's upper bound (or the size just beyond an extensible root) is generated
  /// only when it is at most this; a larger one is reached only through max_list.
  /// (300: e.g. the 255 perceived objects of a v2 container; the fuzz target keeps
  /// most of its messages smaller, since one such list costs a hundred small ones.)
  std::size_t max_bound = 300;
  /// v2: values of the CDD 4.x dialect (any 0..15 VRU sub-profile, its column
  /// counts) and its WITH COMPONENTS rules; else CDD 3.1's.
  bool cdd4 = false;
  /// Probability that a value, size or ENUMERATED index is outside its (non-
  /// extensible) constraint where the bits of its root form can hold it: the
  /// CPMs of a faulty sender, for lenient reading. Encode them with
  /// encode_unchecked (cpm/testkit/unchecked.hpp); encode() refuses them.
  double violations = 0;
  /// Probability that a value is left breaking the rules PER cannot see (a WITH
  /// COMPONENTS constraint, repeated ids, a count below the objects listed), to
  /// hold the rules checked while decoding to validate()'s. Encode with encode_unchecked.
  double rule_breaks = 0;
};

/// Source of randomness: RapidCheck's (inside a property) or a seeded engine.
template <class Rng>
class Generator {
 public:
  Generator(Rng& rng, GenConfig cfg) : rng_(rng), cfg_(cfg) {}

  template <class D>
  void fill(typename D::value_type& v, int depth = 0) {
    using schema::Kind;
    if constexpr (D::kind == Kind::Integer) {
      v = integer(D::value);
    } else if constexpr (D::kind == Kind::Enumerated) {
      using E = typename D::value_type;
      if constexpr (schema::HasCdd4<D>) {
        if (cfg_.cdd4) {
          v = static_cast<E>(integer(D::cdd4::value));
          return fixup<D>(v);
        }
      }
      const std::size_t room = (std::size_t{1} << uper::bits_for_range(D::root.size() - 1)) - D::root.size();
      if (room > 0 && cfg_.violations > 0 && chance(cfg_.violations)) {
        v = static_cast<E>(outside_root_enumerator(D::root.size() + pick(0, room - 1)));
        return;
      }
      std::size_t n = D::root.size() + D::additions.size();
      std::size_t k = pick(0, n - 1 + (D::extensible && cfg_.unknown_extensions ? 1 : 0));
      if (k < D::root.size())
        v = static_cast<E>(D::root[k].value);
      else if (k < n)
        v = static_cast<E>(D::additions[k - D::root.size()].value);
      else
        v = static_cast<E>(unknown_enumerator(D::additions.size() + pick(0, 3)));
    } else if constexpr (D::kind == Kind::Boolean) {
      v = pick(0, 1) == 1;
    } else if constexpr (D::kind == Kind::Null) {
      (void)v;
    } else if constexpr (D::kind == Kind::BitString) {
      v = BitString{};
      std::size_t n = size(D::size, 64);
      for (std::size_t i = 0; i < n; ++i) v.set(i, pick(0, 1) == 1);
      if (n == 0) v.bytes.clear();
    } else if constexpr (D::kind == Kind::OctetString || D::kind == Kind::Utf8String) {
      v.clear();
      std::size_t n = size(D::size, 16);
      for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<typename D::value_type::value_type>(pick(0, 255)));
    } else if constexpr (D::kind == Kind::Ia5String) {
      v.clear();
      std::size_t n = size(D::size, 16);
      for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<char>(pick(32, 126)));
    } else if constexpr (D::kind == Kind::SequenceOf) {
      schema::Range r = D::size;
      if constexpr (schema::HasCdd4<D>) {
        if (cfg_.cdd4) r = D::cdd4::size;
      }
      bool extensible = r.extensible;
      if constexpr (D::interop_size_split) extensible = false;  // the cpmContainers count stays in 1..8
      r.extensible = extensible;
      std::size_t n = size(r, list_depth_ > 1 ? 2 : cfg_.max_list);
      v.resize(n);
      ++list_depth_;
      for (auto& e : v) fill<typename D::element>(e, depth + 1);
      --list_depth_;
    } else if constexpr (D::kind == Kind::Sequence) {
      sequence<D>(v, depth);
    } else if constexpr (D::kind == Kind::Choice) {
      constexpr std::size_t total = D::alternatives::size;
      std::size_t k = pick(0, total - 1 + (D::extensible && cfg_.unknown_extensions ? 1 : 0));
      if (k == total) {
        if constexpr (D::extensible) {
          std::size_t known_ext = 0;
          [&]<class... A>(schema::List<A...>) {
            ((known_ext += A::extension ? 1 : 0), ...);
          }(typename D::alternatives{});
          v = UnknownAlternative{known_ext + pick(0, 5), random_bytes(1, 6)};
        }
        return;
      }
      uper::with_index<total>(k, [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        fill<typename A::type>(v.template emplace<I()>(), depth + 1);
      });
    } else {
      static_assert(D::kind != D::kind, "open types are filled with their key (sequence)");
    }
    fixup<D>(v);
  }

  std::size_t pick(std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<std::size_t>(lo, hi)(rng_); }

 private:
  Rng& rng_;
  GenConfig cfg_;
  int list_depth_ = 0;  // SIZE upper bounds are reached only near the top, to keep messages small

  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

  Bytes random_bytes(std::size_t lo, std::size_t hi) {
    Bytes b(pick(lo, hi));
    for (auto& x : b) x = static_cast<std::uint8_t>(pick(0, 255));
    return b;
  }

  // Beyond `r.upper` but within the bits of its root form: how many such values (0: none).
  static unsigned long long room_above(const schema::Range& r) {
    if (!r.constrained || r.extensible) return 0;
    const auto span = uper::span_of(r);
    const unsigned bits = uper::bits_for_range(span);
    return bits >= 63 ? 0 : (1ULL << bits) - 1 - span;
  }

  long long integer(const schema::Range& r) {
    if (const auto room = room_above(r); room > 0 && cfg_.violations > 0 && chance(cfg_.violations))
      return r.upper + 1 +
             static_cast<long long>(pick(0, static_cast<std::size_t>(std::min<unsigned long long>(room - 1, 1000))));
    if (r.extensible && cfg_.extension_values && chance(0.1)) {
      // outside the root, on either side when there is one
      if (r.constrained)
        return chance(0.5) ? r.upper + 1 + static_cast<long long>(pick(0, 1000))
                           : r.lower - 1 - static_cast<long long>(pick(0, 1000));
      if (r.semi) return r.lower - 1 - static_cast<long long>(pick(0, 1000));
    }
    if (r.constrained) {
      switch (pick(0, 5)) {
        case 0: return r.lower;
        case 1: return r.upper;
        default: {
          auto span = static_cast<unsigned long long>(r.upper) - static_cast<unsigned long long>(r.lower);
          auto off = std::uniform_int_distribution<unsigned long long>(0, span)(rng_);
          return static_cast<long long>(static_cast<unsigned long long>(r.lower) + off);
        }
      }
    }
    if (r.semi) return r.lower + static_cast<long long>(pick(0, chance(0.5) ? 200 : 5000000));
    return static_cast<long long>(pick(0, 2000000)) - 1000000;
  }

  std::size_t size(const schema::Range& r, std::size_t cap) {
    if (const auto room = room_above(r); room > 0 && static_cast<std::size_t>(r.upper) < cfg_.max_bound &&
                                         list_depth_ <= 1 && cfg_.violations > 0 && chance(cfg_.violations))
      return static_cast<std::size_t>(r.upper) + 1 +
             pick(0, static_cast<std::size_t>(std::min<unsigned long long>(room - 1, 2)));
    if (r.extensible && cfg_.extension_values && r.constrained && chance(0.05) &&
        static_cast<std::size_t>(r.upper) + 1 <= cfg_.max_bound && list_depth_ <= 1)
      return static_cast<std::size_t>(r.upper) + 1;  // just beyond the root
    if (r.constrained) {
      auto lo = static_cast<std::size_t>(r.lower);
      auto hi = static_cast<std::size_t>(r.upper);
      auto capped = std::max(lo, std::min(hi, lo + cap));
      switch (pick(0, 4)) {
        case 0: return lo;
        case 1:
          if (hi <= cfg_.max_bound && list_depth_ <= 1) return hi;
          [[fallthrough]];
        default: return pick(lo, capped);
      }
    }
    auto lo = r.semi ? static_cast<std::size_t>(r.lower) : 0;
    return pick(lo, lo + cap);
  }

  template <class D>
  void sequence(typename D::value_type& v, int depth) {
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            using T = typename M::type;
            auto& field = M::get(v);
            if constexpr (T::kind == schema::Kind::OpenType) {
              open_member<M, T>(v, field, depth);
            } else if constexpr (M::presence == schema::Presence::Required && !M::extension) {
              fill<T>(field, depth + 1);
            } else {
              if (chance(cfg_.optional_probability)) {
                field.emplace();
                fill<T>(*field, depth + 1);
                // Canonical PER omits a DEFAULT member that has its default value.
                if constexpr (M::presence == schema::Presence::Default) {
                  if (*field == M::default_value()) field.reset();
                }
              } else {
                field.reset();
              }
            }
          }(),
          ...);
    }(typename D::members{});
    if constexpr (D::extensible) {
      v.unknown_extensions = {};
      if (cfg_.unknown_extensions && chance(0.05)) {
        v.unknown_extensions.count = pick(1, 3);
        v.unknown_extensions.present.emplace_back(pick(0, v.unknown_extensions.count - 1), random_bytes(1, 5));
      }
    }
  }

  template <class M, class T, class Parent>
  void open_member(Parent& parent, typename T::value_type& field, int depth) {
    constexpr std::size_t n = T::alternatives::size;
    std::size_t k = pick(0, n - 1 + (cfg_.unknown_extensions ? 1 : 0));
    if (k == n) {
      M::key_ref(parent) = 6 + static_cast<std::int64_t>(pick(0, 10));  // ids 6..16 are not assigned
      field = OpaqueValue{random_bytes(1, 8)};
      return;
    }
    uper::with_index<n>(k, [&](auto I) {
      using A = typename uper::At<I(), typename T::alternatives>::type;
      M::key_ref(parent) = A::id;
      fill<typename A::type>(field.template emplace<I()>(), depth + 1);
    });
  }

  // The WITH COMPONENTS rules and header values a valid message must satisfy
  // (the codec's rules_impl.hpp checks the same rules).
  template <class D>
  void fixup(typename D::value_type& v) {
    using T = typename D::value_type;
    constexpr bool header = std::is_same_v<T, v1::ItsPduHeader> || std::is_same_v<T, v2::ItsPduHeader>;
    if (!header && cfg_.rule_breaks > 0 && chance(cfg_.rule_breaks)) {
      if constexpr (std::is_same_v<T, v2::PerceivedObjectContainer>) {
        if (v.perceivedObjects.size() >= 2 && chance(0.5))
          v.perceivedObjects.back().objectId = v.perceivedObjects[0].objectId;
        if (chance(0.5)) v.numberOfPerceivedObjects = 0;
      } else if constexpr (std::is_same_v<T, v1::CpmParameters>) {
        if (v.perceivedObjectContainer && v.perceivedObjectContainer->size() >= 2 && chance(0.5))
          v.perceivedObjectContainer->back().objectID = (*v.perceivedObjectContainer)[0].objectID;
        if (chance(0.5)) v.numberOfPerceivedObjects = 0;
      }
      return;  // (the rest of the value's rules unfixed)
    }
    if constexpr (std::is_same_v<T, v1::ItsPduHeader>) {
      v.protocolVersion = 1;
    } else if constexpr (std::is_same_v<T, v2::ItsPduHeader>) {
      v.protocolVersion = 2;
    } else if constexpr (std::is_same_v<T, v1::OffsetPoint>) {
      if (v.nodeOffsetPointxy.index() >= 6) v.nodeOffsetPointxy = v1::NodeOffsetPointXY_node_XY1{1, -1};
    } else if constexpr (std::is_same_v<T, v2::PerceivedObject>) {
      if (!v.objectId) v.objectId = static_cast<std::int64_t>(pick(0, 65535));
    } else if constexpr (std::is_same_v<D, v2::schema::TrailerDataSet>) {
      for (auto& t : v) {
        t.frontOverhang.reset();
        t.rearOverhang.reset();
        t.trailerWidth.reset();
      }
    } else if constexpr (std::is_same_v<T, v2::MapPosition>) {
      if (v.laneId.has_value() == v.connectionId.has_value()) {
        if (v.laneId)
          v.connectionId.reset();
        else
          v.laneId = 1;
      }
    } else if constexpr (std::is_same_v<T, v2::VruClusterInformation>) {
      if (v.clusterBoundingBoxShape && v.clusterBoundingBoxShape->index() >= 3) v.clusterBoundingBoxShape.reset();
    } else if constexpr (std::is_same_v<D, v2::schema::ObjectClass>) {
      if (auto* c = std::get_if<2>(&v)) c->clusterBoundingBoxShape.reset();
      if (auto* t = std::get_if<0>(&v); t && !(*t == 0 || (*t >= 5 && *t <= 11) || *t == 14)) *t = 5;
    } else if constexpr (std::is_same_v<T, v2::PerceivedObjectContainer>) {
      for (auto& o : v.perceivedObjects)
        if (!o.objectId) o.objectId = 0;
    } else if constexpr (std::is_same_v<T, v2::RadialShape> || std::is_same_v<T, v2::RadialShapeDetails>) {
      // CDD 4.x: both vertical opening angles, or neither.
      if (cfg_.cdd4 && v.verticalOpeningAngleStart.has_value() != v.verticalOpeningAngleEnd.has_value())
        v.verticalOpeningAngleEnd = v.verticalOpeningAngleStart;
    }
  }
};

/// A random valid v1 or v2 message.
template <class Rng>
Message random_message(Rng& rng, int version, const GenConfig& cfg = {}) {
  Generator<Rng> g(rng, cfg);
  if (version == 1) {
    v1::CPM m;
    g.template fill<v1::schema::CPM>(m);
    return m;
  }
  v2::CollectivePerceptionMessage m;
  g.template fill<v2::schema::CollectivePerceptionMessage>(m);
  return m;
}

}  // namespace cpm::testkit
