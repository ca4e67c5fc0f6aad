// cpm-modelgen: walks the type descriptors asn1c generated for one CPM version
// and writes the typed C++ model of every type reachable from the roots, plus a
// compile-time schema (constraints, names, member lists) that the generic codec,
// XER printer and test generators are written against. Linked against one
// version's generated code; runs at build time.
//
// It reads the descriptors rather than the ASN.1 text so that the model has
// exactly the constraints asn1c computed (PER-visible ones, after the patches).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
// asn1c copies only the skeletons a module set needs.
#include "INTEGER.h"
#include "NativeEnumerated.h"
#include "NativeInteger.h"
#include "OCTET_STRING.h"
#if __has_include("BOOLEAN.h")
#include "BOOLEAN.h"
#define CPM_HAS_BOOLEAN 1
#endif
#if __has_include("NULL.h")
#include "NULL.h"
#define CPM_HAS_NULL 1
#endif
#include "asn_application.h"
#include "constr_CHOICE.h"
#include "constr_SEQUENCE.h"
#include "constr_SEQUENCE_OF.h"
extern asn_TYPE_descriptor_t* asn_pdu_collection[];
}

namespace {

// In C++ the flags enum is scoped inside asn1c's struct.
constexpr int APC_SEMI_CONSTRAINED = asn_per_constraint_s::APC_SEMI_CONSTRAINED;
constexpr int APC_CONSTRAINED = asn_per_constraint_s::APC_CONSTRAINED;
constexpr int APC_EXTENSIBLE = asn_per_constraint_s::APC_EXTENSIBLE;

[[noreturn]] void die(const std::string& msg) {
  std::cerr << "cpm-modelgen: " << msg << "\n";
  std::exit(1);
}

enum class Kind {
  Integer,
  Enumerated,
  Boolean,
  Null,
  BitString,
  OctetString,
  Ia5String,
  Utf8String,
  NumericString,
  Sequence,
  SequenceOf,
  Choice,
  OpenType
};

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Integer: return "Integer";
    case Kind::Enumerated: return "Enumerated";
    case Kind::Boolean: return "Boolean";
    case Kind::Null: return "Null";
    case Kind::BitString: return "BitString";
    case Kind::OctetString: return "OctetString";
    case Kind::Ia5String: return "Ia5String";
    case Kind::Utf8String: return "Utf8String";
    case Kind::NumericString: return "NumericString";
    case Kind::Sequence: return "Sequence";
    case Kind::SequenceOf: return "SequenceOf";
    case Kind::Choice: return "Choice";
    case Kind::OpenType: return "OpenType";
  }
  return "?";
}

// asn1c's derived types copy their base's function pointers lazily, on first
// use; calling free_struct on NULL triggers that without touching any value.
void resolve(asn_TYPE_descriptor_t* td) {
  for (int i = 0; i < 16; ++i) {
    auto before = td->uper_decoder;
    td->free_struct(td, nullptr, 0);
    if (td->uper_decoder == before) break;
  }
}

ber_tlv_tag_t universal_tag(const asn_TYPE_descriptor_t* td) {
  if (td->tags_count <= 0) return 0;
  return BER_TAG_VALUE(td->tags[td->tags_count - 1]);
}

Kind kind_of(asn_TYPE_descriptor_t* td) {
  resolve(td);
  auto d = td->uper_decoder;
  if (d == asn_DEF_NativeEnumerated.uper_decoder) return Kind::Enumerated;
  if (d == asn_DEF_NativeInteger.uper_decoder || d == asn_DEF_INTEGER.uper_decoder) {
    return universal_tag(td) == 10 ? Kind::Enumerated : Kind::Integer;
  }
#ifdef CPM_HAS_BOOLEAN
  if (d == asn_DEF_BOOLEAN.uper_decoder) return Kind::Boolean;
#endif
#ifdef CPM_HAS_NULL
  if (d == asn_DEF_NULL.uper_decoder) return Kind::Null;
#endif
  if (d == SEQUENCE_decode_uper) return Kind::Sequence;
  if (d == SEQUENCE_OF_decode_uper) return Kind::SequenceOf;
  if (d == CHOICE_decode_uper) return Kind::Choice;
  switch (universal_tag(td)) {
    case 3: return Kind::BitString;
    case 4: return Kind::OctetString;
    case 12: return Kind::Utf8String;
    case 18: return Kind::NumericString;
    case 22: return Kind::Ia5String;
    default: break;
  }
  die(std::string("unsupported ASN.1 type kind for ") + td->name);
}

std::string cpp_ident(std::string s) {
  std::replace(s.begin(), s.end(), '-', '_');
  static const std::set<std::string> reserved = {
      "alignas", "alignof",  "and",       "asm",      "auto",     "bool",      "break", "case",     "catch",
      "char",    "class",    "const",     "continue", "default",  "delete",    "do",    "double",   "else",
      "enum",    "explicit", "export",    "extern",   "false",    "float",     "for",   "friend",   "goto",
      "if",      "inline",   "int",       "long",     "mutable",  "namespace", "new",   "not",      "operator",
      "or",      "private",  "protected", "public",   "register", "return",    "short", "signed",   "sizeof",
      "static",  "struct",   "switch",    "template", "this",     "throw",     "true",  "try",      "typedef",
      "typeid",  "typename", "union",     "unsigned", "using",    "virtual",   "void",  "volatile", "while",
      "xor",     "NULL",     "errno",     "unix",     "linux",    "major",     "minor"};
  if (reserved.count(s)) s += "_";
  return s;
}

struct Range {
  bool constrained = false;  // both bounds known
  bool semi = false;         // lower bound only
  bool extensible = false;
  long lb = 0, ub = 0;
};

Range range_of(const asn_per_constraint_t& c) {
  Range r;
  if (c.flags & APC_EXTENSIBLE) r.extensible = true;
  if (c.flags & APC_CONSTRAINED) {
    r.constrained = true;
    r.lb = c.lower_bound;
    r.ub = c.upper_bound;
  } else if (c.flags & APC_SEMI_CONSTRAINED) {
    r.semi = true;
    r.lb = c.lower_bound;
  }
  return r;
}

std::string range_expr(const Range& r) {
  std::ostringstream o;
  o << "::cpm::schema::Range{" << (r.constrained ? "true" : "false") << ", " << (r.semi ? "true" : "false") << ", "
    << (r.extensible ? "true" : "false") << ", " << r.lb << "LL, " << r.ub << "LL}";
  return o.str();
}

std::string range_text(const Range& r) {
  std::ostringstream o;
  if (r.constrained)
    o << "(" << r.lb << ".." << r.ub << (r.extensible ? ", ..." : "") << ")";
  else if (r.semi)
    o << "(" << r.lb << "..MAX" << (r.extensible ? ", ..." : "") << ")";
  else
    o << "(unconstrained)";
  return o.str();
}

struct Node;

struct Member {
  std::string asn_name;  // ASN.1 identifier
  std::string cpp_name;  // C++ field name
  Node* type = nullptr;
  bool optional = false;
  bool has_default = false;
  std::string default_expr;  // C++ expression of the default value
  bool extension = false;    // extension addition
  std::string cdd4_name;     // its name in the CDD 4.x dialect, where that differs
};

struct Alternative {
  std::string asn_name;
  Node* type = nullptr;
  bool extension = false;
  long open_id = 0;       // open types: the key value
  std::string cdd4_name;  // its name in the CDD 4.x dialect, where that differs
};

struct Node {
  asn_TYPE_descriptor_t* td = nullptr;
  const asn_per_constraints_t* pc = nullptr;  // effective PER constraints
  Kind kind{};
  std::string asn_name;      // ASN.1 type name ("" for builtin)
  std::string xml_tag;       // tag used in XER for SEQUENCE OF elements
  std::string cpp_model;     // model type name or expression
  std::string schema_name;   // schema struct name
  bool named_model = false;  // declares a named C++ type
  bool emitted = false;
  bool visiting = false;
  Range value, size;
  // enumerated
  std::vector<std::pair<long, std::string>> root_enum, ext_enum;
  // composite
  std::vector<Member> members;
  bool extensible = false;
  std::vector<Alternative> alts;
  Node* element = nullptr;
  // open type
  std::string open_key;       // sibling member holding the key
  bool interop_size = false;  // the cpmContainers length split
  std::string comment;
  // The CDD 4.x dialect (CDD-EDITIONS.md), where this type's bits differ there.
  bool cdd4 = false;
  Kind cdd4_kind{};
  Range cdd4_value, cdd4_size;
  std::vector<std::pair<long, std::string>> cdd4_named;  // INTEGER named numbers in 4.x
  std::string cdd4_asn_name;
};

// One type of the other dialect's schema, as written by --digest.
struct DigestNode {
  std::string kind, asn_name;
  Range value, size;
  bool extensible = false;
  std::vector<std::pair<long, std::string>> root_enum, ext_enum;
  struct Child {
    std::string name, type, presence;
    bool extension = false;
  };
  std::vector<Child> children;  // members, alternatives, or the element
};

struct OpenTypeSpec {
  std::string parent, member, key;
  std::vector<std::pair<long, std::string>> alts;
};

std::vector<std::string> split(const std::string& s, char c);

// The line without its /* ... */ comments (the CDD's documentation blocks
// quote constraints: "size constraint changed to SIZE(1..16, ...)").
std::string strip_block_comments(const std::string& line, bool& in_block) {
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (in_block) {
      if (line.compare(i, 2, "*/") == 0) {
        in_block = false;
        ++i;
      }
    } else if (line.compare(i, 2, "/*") == 0) {
      in_block = true;
      ++i;
    } else {
      out += line[i];
    }
  }
  return out;
}

class Generator {
 public:
  std::map<const asn_TYPE_descriptor_t*, std::string> named;
  std::vector<std::unique_ptr<Node>> nodes;
  std::map<std::pair<const asn_TYPE_descriptor_t*, const asn_per_constraints_t*>, Node*> by_key;
  std::vector<Node*> order;  // model declaration order (dependencies first)
  std::vector<OpenTypeSpec> open_types;
  std::set<std::string> interop_size_types;
  std::set<std::string> used_names;
  // (Type, member) -> DEFAULT value as written, from the patched modules:
  // asn1c 0.9.28 emits no default_value for a BOOLEAN DEFAULT.
  std::map<std::pair<std::string, std::string>, std::string> text_defaults;

  void read_defaults(const std::vector<std::string>& files) {
    std::regex assign(R"(^([A-Za-z][A-Za-z0-9-]*)\s*::=)");
    std::regex member(R"(^\s*([a-z][A-Za-z0-9-]*)\s+.*\bDEFAULT\s+([A-Za-z0-9-]+))");
    for (auto& f : files) {
      std::ifstream in(f);
      std::string line, current;
      while (std::getline(in, line)) {
        auto c = line.find("--");
        if (c != std::string::npos) line = line.substr(0, c);
        std::smatch m;
        if (std::regex_search(line, m, assign)) current = m[1];
        if (std::regex_search(line, m, member) && !current.empty()) text_defaults[{current, m[1]}] = m[2];
      }
    }
  }

  std::string default_from_text(const std::string& type, const std::string& member, Node* t) {
    auto it = text_defaults.find({type, member});
    if (it == text_defaults.end()) return "";
    const std::string& v = it->second;
    switch (t->kind) {
      case Kind::Boolean:
        if (v == "TRUE") return "true";
        if (v == "FALSE") return "false";
        break;
      case Kind::Integer:
        if (std::regex_match(v, std::regex("-?[0-9]+"))) return v + "LL";
        break;
      case Kind::Enumerated:
        for (auto* list : {&t->root_enum, &t->ext_enum})
          for (auto& [num, name] : *list)
            if (name == v) return t->cpp_model + "{" + std::to_string(num) + "}";
        break;
      default: break;
    }
    die("cannot use DEFAULT " + v + " of " + type + "." + member);
  }

  Generator() {
    for (asn_TYPE_descriptor_t** td = asn_pdu_collection; *td; ++td) named[*td] = (*td)->name;
  }

  asn_TYPE_descriptor_t* find(const std::string& name) {
    for (auto& [td, n] : named)
      if (n == name) return const_cast<asn_TYPE_descriptor_t*>(td);
    die("no type named " + name);
  }

  std::string unique(std::string base) {
    base = cpp_ident(base);
    std::string n = base;
    for (int i = 2; used_names.count(n); ++i) n = base + std::to_string(i);
    used_names.insert(n);
    return n;
  }

  // context_name: a name for anonymous types (Parent_member)
  Node* node(asn_TYPE_descriptor_t* td, const asn_per_constraints_t* member_pc, const std::string& context_name) {
    resolve(td);
    const asn_per_constraints_t* pc = member_pc ? member_pc : td->per_constraints;
    auto key = std::make_pair((const asn_TYPE_descriptor_t*)td, pc);
    if (auto it = by_key.find(key); it != by_key.end()) return it->second;
    auto n = std::make_unique<Node>();
    Node* p = n.get();
    nodes.push_back(std::move(n));
    by_key[key] = p;
    p->td = td;
    p->pc = pc;
    p->kind = kind_of(td);
    bool is_named = named.count(td) > 0;
    p->asn_name = is_named ? td->name : "";
    p->xml_tag = td->xml_tag;
    // a named type used with an extra PER-visible constraint gets its own schema entry
    bool override_pc = is_named && member_pc && member_pc != td->per_constraints;
    std::string base = is_named && !override_pc ? std::string(td->name) : context_name;
    p->schema_name = unique(base);
    if (pc) {
      p->value = range_of(pc->value);
      p->size = range_of(pc->size);
    }
    switch (p->kind) {
      case Kind::Integer:
        p->cpp_model = is_named ? cpp_ident(td->name) : "std::int64_t";
        p->named_model = is_named;
        if (override_pc) p->cpp_model = cpp_ident(td->name);
        break;
      case Kind::Boolean: p->cpp_model = "bool"; break;
      case Kind::Null: p->cpp_model = "::cpm::Null"; break;
      case Kind::BitString: p->cpp_model = "::cpm::BitString"; break;
      case Kind::OctetString: p->cpp_model = "::cpm::Bytes"; break;
      case Kind::Ia5String:
      case Kind::Utf8String:
      case Kind::NumericString: p->cpp_model = "std::string"; break;
      case Kind::Enumerated:
        fill_enum(p, is_named ? std::string(td->name) : context_name);
        if (override_pc) p->cpp_model = cpp_ident(td->name);
        break;
      case Kind::Sequence: fill_sequence(p, is_named ? std::string(td->name) : context_name); break;
      case Kind::Choice: fill_choice(p, is_named ? std::string(td->name) : context_name); break;
      case Kind::SequenceOf: fill_sequence_of(p, is_named ? std::string(td->name) : context_name); break;
      case Kind::OpenType: break;
    }
    if (p->kind == Kind::SequenceOf && is_named && interop_size_types.count(td->name)) p->interop_size = true;
    if (!p->emitted && (p->named_model || p->kind == Kind::Sequence || p->kind == Kind::Choice ||
                        p->kind == Kind::Enumerated || p->kind == Kind::SequenceOf))
      ;
    return p;
  }

  void fill_enum(Node* p, const std::string& name) {
    auto* spec = static_cast<const asn_INTEGER_specifics_t*>(p->td->specifics);
    if (!spec) die("enumerated without map: " + name);
    int root_count = spec->extension ? spec->extension - 1 : spec->map_count;
    for (int i = 0; i < spec->map_count; ++i) {
      auto& e = spec->value2enum[i];
      (i < root_count ? p->root_enum : p->ext_enum).push_back({e.nat_value, e.enum_name});
    }
    p->extensible = spec->extension != 0;
    if (p->named_model || named.count(p->td)) {
      p->cpp_model = cpp_ident(name);
    } else {
      p->cpp_model = p->schema_name;
    }
    p->named_model = true;
    record(p);
  }

  void fill_sequence(Node* p, const std::string& name) {
    p->cpp_model = named.count(p->td) ? cpp_ident(name) : p->schema_name;
    p->named_model = true;
    p->visiting = true;
    auto* spec = static_cast<const asn_SEQUENCE_specifics_t*>(p->td->specifics);
    p->extensible = spec->ext_after >= 0;
    for (int i = 0; i < p->td->elements_count; ++i) {
      asn_TYPE_member_t& m = p->td->elements[i];
      Member mm;
      mm.asn_name = m.name;
      mm.cpp_name = cpp_ident(m.name);
      mm.extension = p->extensible && i > spec->ext_after && i < spec->ext_before;
      bool opt = false;
      for (int k = 0; k < spec->roms_count + spec->aoms_count; ++k)
        if (spec->oms[k] == i) opt = true;
      // members with a DEFAULT appear in oms too, asn1c marks them with default_value
      mm.optional = opt || mm.extension;
      std::string ctx = cpp_ident(name) + "_" + cpp_ident(m.name);
      const OpenTypeSpec* ot = open_type(name, m.name);
      if (ot) {
        mm.type = open_node(*ot, ctx);
      } else {
        mm.type = node(m.type, m.per_constraints, ctx);
      }
      if (m.default_value) {
        mm.has_default = true;
        mm.default_expr = default_of(m, mm.type);
      } else if (auto d = default_from_text(name, m.name, mm.type); !d.empty()) {
        mm.has_default = true;
        mm.default_expr = d;
      }
      p->members.push_back(mm);
    }
    p->visiting = false;
    record(p);
  }

  std::string default_of(asn_TYPE_member_t& m, Node* t) {
    void* ptr = nullptr;
    if (m.default_value(1, &ptr) != 0 || !ptr) die(std::string("cannot read DEFAULT of ") + m.name);
    std::string expr;
    switch (t->kind) {
      case Kind::Integer: expr = std::to_string(*static_cast<long*>(ptr)) + "LL"; break;
      case Kind::Enumerated: expr = t->cpp_model + "{" + std::to_string(*static_cast<long*>(ptr)) + "}"; break;
      case Kind::Boolean: expr = *static_cast<int*>(ptr) ? "true" : "false"; break;  // BOOLEAN_t is int
      default: die(std::string("unsupported DEFAULT kind for ") + m.name);
    }
    free(ptr);
    return expr;
  }

  const OpenTypeSpec* open_type(const std::string& parent, const std::string& member) {
    for (auto& o : open_types)
      if (o.parent == parent && o.member == member) return &o;
    return nullptr;
  }

  Node* open_node(const OpenTypeSpec& ot, const std::string& ctx) {
    auto n = std::make_unique<Node>();
    Node* p = n.get();
    nodes.push_back(std::move(n));
    p->kind = Kind::OpenType;
    p->schema_name = unique(ctx);
    p->cpp_model = p->schema_name;
    p->named_model = true;
    p->open_key = ot.key;
    p->asn_name = "";
    p->xml_tag = ot.member;
    for (auto& [id, tname] : ot.alts) {
      Alternative a;
      a.asn_name = tname;
      a.open_id = id;
      a.type = node(find(tname), nullptr, tname);
      p->alts.push_back(a);
    }
    p->extensible = true;  // unknown ids survive as opaque bytes
    record(p);
    return p;
  }

  void fill_choice(Node* p, const std::string& name) {
    p->cpp_model = named.count(p->td) ? cpp_ident(name) : p->schema_name;
    p->named_model = true;
    auto* spec = static_cast<const asn_CHOICE_specifics_t*>(p->td->specifics);
    p->extensible = spec->ext_start >= 0;
    for (int i = 0; i < p->td->elements_count; ++i) {
      asn_TYPE_member_t& m = p->td->elements[i];
      Alternative a;
      a.asn_name = m.name;
      a.extension = p->extensible && i >= spec->ext_start;
      a.type = node(m.type, m.per_constraints, cpp_ident(name) + "_" + cpp_ident(m.name));
      p->alts.push_back(a);
    }
    record(p);
  }

  void fill_sequence_of(Node* p, const std::string& name) {
    asn_TYPE_member_t& m = p->td->elements[0];
    p->element = node(m.type, m.per_constraints, cpp_ident(name) + "_element");
    if (named.count(p->td)) {
      p->cpp_model = cpp_ident(name);
      p->named_model = true;
    } else {
      p->cpp_model = "std::vector<" + p->element->cpp_model + ">";
    }
    record(p);
  }

  void record(Node* p) { order.push_back(p); }

  // ---------------------------------------------------------------- output
  std::string model_decl(Node* p) {
    std::ostringstream o;
    switch (p->kind) {
      case Kind::Integer:
        o << "/// " << p->asn_name << " ::= INTEGER " << range_text(p->value) << "\n";
        o << "using " << p->cpp_model << " = std::int64_t;\n";
        break;
      case Kind::Enumerated: {
        o << "/// ENUMERATED" << (p->extensible ? " (extensible)" : "") << "\n";
        o << "enum class " << p->cpp_model << " : std::int64_t {";
        bool first = true;
        std::set<long> values;
        for (auto* list : {&p->root_enum, &p->ext_enum})
          for (auto& [v, n] : *list) {
            o << (first ? "\n" : ",\n") << "  " << cpp_ident(n) << " = " << v;
            first = false;
            values.insert(v);
          }
        // Codes only CDD 4.x names (its INTEGER form of the type): one model for both dialects.
        for (auto& [v, n] : p->cdd4_named)
          if (!values.count(v)) o << ",\n  " << cpp_ident(n) << " = " << v << ",  // CDD 4.x only";
        o << "\n};\n";
        break;
      }
      case Kind::Sequence: {
        o << "struct " << p->cpp_model << " {\n";
        for (auto& m : p->members) {
          std::string t = m.type->cpp_model;
          if (m.optional || m.has_default) t = "std::optional<" + t + ">";
          o << "  " << t << " " << m.cpp_name << "{};";
          if (m.has_default) o << "  // DEFAULT " << m.default_expr << " when absent";
          if (m.extension) o << "  // extension addition";
          o << "\n";
        }
        if (p->extensible) o << "  ::cpm::UnknownExtensions unknown_extensions{};  // additions from a newer version\n";
        o << "  bool operator==(const " << p->cpp_model << "&) const = default;\n";
        o << "};\n";
        break;
      }
      case Kind::Choice:
      case Kind::OpenType: {
        o << "using " << p->cpp_model << " = std::variant<";
        for (size_t i = 0; i < p->alts.size(); ++i) o << (i ? ", " : "") << p->alts[i].type->cpp_model;
        if (p->extensible)
          o << (p->alts.empty() ? "" : ", ")
            << (p->kind == Kind::OpenType ? "::cpm::OpaqueValue" : "::cpm::UnknownAlternative");
        o << ">;\n";
        break;
      }
      case Kind::SequenceOf:
        o << "using " << p->cpp_model << " = std::vector<" << p->element->cpp_model << ">;\n";
        break;
      default: break;
    }
    return o.str();
  }

  // Forward declarations let std::vector/variant aliases name structs declared later.
  void emit_model(std::ostream& o, const std::string& ns) {
    o << "// Generated by cpm-modelgen from the asn1c descriptors. Do not edit.\n#pragma once\n"
         "#include <cstdint>\n#include <optional>\n#include <string>\n#include <variant>\n#include <vector>\n"
         "#include \"cpm/model_support.hpp\"\n\nnamespace "
      << ns << " {\n\n";
    // Emit in dependency order: a DFS from every recorded node.
    std::set<Node*> done;
    std::vector<Node*> out;
    std::function<void(Node*)> visit = [&](Node* p) {
      if (done.count(p)) return;
      done.insert(p);
      for (auto& m : p->members) visit(m.type);
      for (auto& a : p->alts) visit(a.type);
      if (p->element) visit(p->element);
      out.push_back(p);
    };
    for (auto* p : order) visit(p);
    std::set<std::string> declared;
    for (auto* p : out) {
      if (!p->named_model) continue;
      if (declared.count(p->cpp_model)) continue;
      declared.insert(p->cpp_model);
      o << model_decl(p) << "\n";
    }
    o << "}  // namespace " << ns << "\n";
  }

  std::string str(const std::string& s) { return "\"" + s + "\""; }

  void emit_schema(std::ostream& o, const std::string& ns, const std::string& model_header,
                   const std::vector<std::string>& roots) {
    o << "// Generated by cpm-modelgen. Compile-time schema of " << ns << ". Do not edit.\n#pragma once\n"
      << "#include \"" << model_header << "\"\n#include \"cpm/schema_support.hpp\"\n\nnamespace " << ns
      << "::schema {\n\n";
    std::set<Node*> done;
    std::vector<Node*> out;
    std::function<void(Node*)> visit = [&](Node* p) {
      if (done.count(p)) return;
      done.insert(p);
      for (auto& m : p->members) visit(m.type);
      for (auto& a : p->alts) visit(a.type);
      if (p->element) visit(p->element);
      out.push_back(p);
    };
    for (auto* p : order) visit(p);
    for (auto* p : out) {
      std::string model = "::" + ns + "::" + p->cpp_model;
      if (p->cpp_model.rfind("std::", 0) == 0 || p->cpp_model.rfind("::", 0) == 0 || p->cpp_model == "bool")
        model = p->cpp_model;
      if (p->kind == Kind::SequenceOf && !p->named_model) model = "std::vector<" + qualified(ns, p->element) + ">";
      o << "struct " << p->schema_name << " {\n";
      o << "  static constexpr ::cpm::schema::Kind kind = ::cpm::schema::Kind::" << kind_name(p->kind) << ";\n";
      o << "  using value_type = " << model << ";\n";
      o << "  static constexpr const char* name = " << str(p->asn_name) << ";\n";
      o << "  static constexpr const char* xml_tag = " << str(p->xml_tag) << ";\n";
      switch (p->kind) {
        case Kind::Integer:
          o << "  static constexpr ::cpm::schema::Range value = " << range_expr(p->value) << ";\n";
          break;
        case Kind::Enumerated:
          o << "  static constexpr bool extensible = " << (p->extensible ? "true" : "false") << ";\n";
          for (auto [list, nm] : {std::pair{&p->root_enum, "root"}, std::pair{&p->ext_enum, "additions"}}) {
            o << "  static constexpr std::array<::cpm::schema::Enumerator, " << list->size() << "> " << nm << "{{";
            for (size_t i = 0; i < list->size(); ++i)
              o << (i ? ", " : "") << "{" << (*list)[i].first << "LL, " << str((*list)[i].second) << "}";
            o << "}};\n";
          }
          break;
        case Kind::BitString:
        case Kind::OctetString:
        case Kind::Ia5String:
        case Kind::Utf8String:
        case Kind::NumericString:
          o << "  static constexpr ::cpm::schema::Range size = " << range_expr(p->size) << ";\n";
          if (p->kind == Kind::Ia5String || p->kind == Kind::NumericString)
            o << "  static constexpr ::cpm::schema::Range alphabet = " << range_expr(p->value) << ";\n";
          break;
        case Kind::SequenceOf:
          o << "  static constexpr ::cpm::schema::Range size = " << range_expr(p->size) << ";\n";
          o << "  static constexpr bool interop_size_split = " << (p->interop_size ? "true" : "false") << ";\n";
          o << "  using element = " << p->element->schema_name << ";\n";
          break;
        case Kind::Sequence: {
          o << "  static constexpr bool extensible = " << (p->extensible ? "true" : "false") << ";\n";
          int idx = 0;
          for (auto& m : p->members) {
            o << "  struct m" << idx << " {\n";
            o << "    using type = " << m.type->schema_name << ";\n";
            o << "    static constexpr const char* name = " << str(m.asn_name) << ";\n";
            o << "    static constexpr ::cpm::schema::Presence presence = ::cpm::schema::Presence::"
              << (m.has_default ? "Default" : (m.optional ? "Optional" : "Required")) << ";\n";
            o << "    static constexpr bool extension = " << (m.extension ? "true" : "false") << ";\n";
            if (!m.cdd4_name.empty()) o << "    static constexpr const char* cdd4_name = " << str(m.cdd4_name) << ";\n";
            o << "    template <class T> static constexpr auto& get(T& v) { return v." << m.cpp_name << "; }\n";
            if (m.has_default)
              o << "    static constexpr typename type::value_type default_value() { return " << qualify_default(ns, m)
                << "; }\n";
            if (m.type->kind == Kind::OpenType) {
              std::string key_cpp = cpp_ident(m.type->open_key);
              o << "    static constexpr const char* key_name = " << str(m.type->open_key) << ";\n";
              o << "    template <class T> static constexpr std::int64_t key(const T& v) { return "
                   "static_cast<std::int64_t>(v."
                << key_cpp << "); }\n";
              o << "    template <class T> static constexpr auto& key_ref(T& v) { return v." << key_cpp << "; }\n";
            }
            o << "  };\n";
            ++idx;
          }
          o << "  using members = ::cpm::schema::List<";
          for (int i = 0; i < idx; ++i) o << (i ? ", " : "") << "m" << i;
          o << ">;\n";
          break;
        }
        case Kind::Choice:
        case Kind::OpenType: {
          o << "  static constexpr bool extensible = " << (p->extensible ? "true" : "false") << ";\n";
          int idx = 0;
          for (auto& a : p->alts) {
            o << "  struct a" << idx << " {\n";
            o << "    using type = " << a.type->schema_name << ";\n";
            o << "    static constexpr const char* name = " << str(a.asn_name) << ";\n";
            o << "    static constexpr bool extension = " << (a.extension ? "true" : "false") << ";\n";
            if (!a.cdd4_name.empty()) o << "    static constexpr const char* cdd4_name = " << str(a.cdd4_name) << ";\n";
            o << "    static constexpr std::int64_t id = " << a.open_id << ";\n";
            o << "  };\n";
            ++idx;
          }
          o << "  using alternatives = ::cpm::schema::List<";
          for (int i = 0; i < idx; ++i) o << (i ? ", " : "") << "a" << i;
          o << ">;\n";
          break;
        }
        default: break;
      }
      if (p->cdd4) {
        // The same place's type in CDD 4.x, where its bits differ (CDD-EDITIONS.md).
        o << "  struct cdd4 {\n";
        o << "    static constexpr ::cpm::schema::Kind kind = ::cpm::schema::Kind::" << kind_name(p->cdd4_kind)
          << ";\n";
        if (p->cdd4_kind == Kind::SequenceOf) {
          o << "    static constexpr ::cpm::schema::Range size = " << range_expr(p->cdd4_size) << ";\n";
        } else {
          o << "    static constexpr ::cpm::schema::Range value = " << range_expr(p->cdd4_value) << ";\n";
          o << "    static constexpr std::array<::cpm::schema::Enumerator, " << p->cdd4_named.size() << "> named{{";
          for (size_t i = 0; i < p->cdd4_named.size(); ++i)
            o << (i ? ", " : "") << "{" << p->cdd4_named[i].first << "LL, " << str(p->cdd4_named[i].second) << "}";
          o << "}};\n";
        }
        o << "  };\n";
      }
      o << "};\n\n";
    }
    o << "/// The types whose bits differ in the CDD 4.x dialect (each has a `cdd4` member).\n";
    o << "inline constexpr std::array<const char*, "
      << std::count_if(nodes.begin(), nodes.end(), [](auto& n) { return n->cdd4; }) << "> cdd4_wire_differences{{";
    bool first_diff = true;
    for (auto& n : nodes)
      if (n->cdd4) {
        o << (first_diff ? "" : ", ") << str(n->asn_name.empty() ? n->schema_name : n->asn_name);
        first_diff = false;
      }
    o << "}};\n\n";
    o << "}  // namespace " << ns << "::schema\n";
    (void)roots;
  }

  std::string qualified(const std::string& ns, Node* p) {
    const std::string& m = p->cpp_model;
    if (m.rfind("std::", 0) == 0 || m.rfind("::", 0) == 0 || m == "bool") return m;
    return "::" + ns + "::" + m;
  }

  std::string qualify_default(const std::string& ns, const Member& m) {
    if (m.type->kind == Kind::Enumerated) return "::" + ns + "::" + m.default_expr;
    return m.default_expr;
  }

  // Every "SIZE(..., ...)" in the patched modules must be extensible in the
  // generated code (ASN1C-NOTES point 4). Returns the number of failures.
  int check_sizes(const std::vector<std::string>& files) {
    int failures = 0, checked = 0;
    std::regex assign(R"(^([A-Za-z][A-Za-z0-9-]*)\s*::=)");
    std::regex ext_size(R"(SIZE\s*\(\s*[^()]*,\s*\.\.\.\s*\))");
    std::regex member_line(R"(^\s*([a-z][A-Za-z0-9-]*)\s)");
    for (auto& f : files) {
      std::ifstream in(f);
      if (!in) die("cannot read " + f);
      std::string line, current;
      bool in_body = false, in_block = false;
      while (std::getline(in, line)) {
        line = strip_block_comments(line, in_block);
        auto cpos = line.find("--");
        if (cpos != std::string::npos) line = line.substr(0, cpos);
        std::smatch m;
        if (std::regex_search(line, m, assign)) {
          current = m[1];
          in_body = line.find('{') != std::string::npos &&
                    (line.find("SEQUENCE {") != std::string::npos || line.find("CHOICE {") != std::string::npos ||
                     line.find("SEQUENCE{") != std::string::npos || line.find("CHOICE{") != std::string::npos);
        }
        if (!std::regex_search(line, ext_size) || current.empty()) continue;
        if (!named_type_exists(current)) continue;  // a value or class, not a type
        ++checked;
        asn_TYPE_descriptor_t* td = find(current);
        resolve(td);
        const asn_per_constraints_t* pc = td->per_constraints;
        std::string where = current;
        std::smatch mm;
        if (in_body && !std::regex_search(line, m, assign) && std::regex_search(line, mm, member_line)) {
          std::string member = mm[1];
          where += "." + member;
          pc = nullptr;
          for (int i = 0; i < td->elements_count; ++i)
            if (member == td->elements[i].name) {
              pc = td->elements[i].per_constraints;
              if (!pc) {
                resolve(td->elements[i].type);
                pc = td->elements[i].type->per_constraints;
              }
            }
        }
        if (!pc || !(pc->size.flags & APC_EXTENSIBLE)) {
          std::cerr << "cpm-modelgen: " << f << ": " << where
                    << " has an extensible SIZE in the module but not in the generated code\n";
          ++failures;
        }
      }
    }
    std::cout << "cpm-modelgen: " << checked << " extensible SIZE constraints checked, " << failures << " lost\n";
    if (checked == 0) die("no extensible SIZE constraint found: the check itself is broken");
    return failures;
  }

  // ------------------------------------------------------- CDD dialects
  // --digest writes this schema as text; a run over the other dialect's
  // descriptors reads it (--cdd4-digest) and walks both from the root in
  // parallel, so every wire difference of CDD 4.x is derived from the modules.
  static std::string range_digest(const Range& r) {
    std::ostringstream o;
    o << r.constrained << ' ' << r.semi << ' ' << r.extensible << ' ' << r.lb << ' ' << r.ub;
    return o.str();
  }
  void write_digest(std::ostream& o) {
    std::set<Node*> done;
    for (auto& n : nodes) {
      Node* p = n.get();
      o << "N\t" << p->schema_name << '\t' << kind_name(p->kind) << '\t' << (p->asn_name.empty() ? "-" : p->asn_name)
        << '\t' << p->extensible << '\t' << range_digest(p->value) << '\t' << range_digest(p->size) << '\n';
      for (auto [list, tag] : {std::pair{&p->root_enum, "r"}, std::pair{&p->ext_enum, "x"}})
        for (auto& [v, nm] : *list) o << "E\t" << tag << '\t' << v << '\t' << nm << '\n';
      for (auto& m : p->members)
        o << "C\t" << m.asn_name << '\t' << m.type->schema_name << '\t'
          << (m.has_default ? "D" : (m.optional ? "O" : "R")) << '\t' << m.extension << '\n';
      for (auto& a : p->alts) o << "C\t" << a.asn_name << '\t' << a.type->schema_name << "\tA\t" << a.extension << '\n';
      if (p->element) o << "C\t-\t" << p->element->schema_name << "\tL\t0\n";
    }
  }

  std::map<std::string, DigestNode> other;
  std::map<std::string, std::vector<std::pair<long, std::string>>> other_named;  // INTEGER named numbers, 4.x text
  std::map<Node*, std::string> paired;
  std::vector<std::string> cdd4_report;

  static Range parse_range(std::istringstream& in) {
    Range r;
    in >> r.constrained >> r.semi >> r.extensible >> r.lb >> r.ub;
    return r;
  }
  void read_digest(const std::string& file) {
    std::ifstream in(file);
    if (!in) die("cannot read " + file);
    std::string line;
    DigestNode* cur = nullptr;
    while (std::getline(in, line)) {
      auto f = split(line, '\t');
      if (f[0] == "N" && f.size() == 7) {
        cur = &other[f[1]];
        cur->kind = f[2];
        cur->asn_name = f[3] == "-" ? "" : f[3];
        cur->extensible = f[4] == "1";
        std::istringstream v(f[5]), z(f[6]);
        cur->value = parse_range(v);
        cur->size = parse_range(z);
      } else if (f[0] == "E" && f.size() == 4 && cur) {
        (f[1] == "r" ? cur->root_enum : cur->ext_enum).push_back({std::stol(f[2]), f[3]});
      } else if (f[0] == "C" && f.size() == 5 && cur) {
        cur->children.push_back({f[1], f[2], f[3], f[4] == "1"});
      } else {
        die(file + ": malformed digest line: " + line);
      }
    }
  }
  // `Name ::= INTEGER { a(0), b(1) } (..)` of the other dialect's module text.
  void read_named_numbers(const std::string& file) {
    std::ifstream in(file);
    if (!in) die("cannot read " + file);
    std::regex head(R"(^([A-Z][A-Za-z0-9-]*)\s*::=\s*INTEGER\s*\{)");
    std::regex item(R"(([a-z][A-Za-z0-9-]*)\s*\(\s*(-?[0-9]+)\s*\))");
    std::string line, current, body;
    while (std::getline(in, line)) {
      auto c = line.find("--");
      if (c != std::string::npos) line = line.substr(0, c);
      std::smatch m;
      if (current.empty() && std::regex_search(line, m, head)) {
        current = m[1];
        body = m.suffix();
      } else if (!current.empty()) {
        body += " " + line;
      }
      if (!current.empty() && body.find('}') != std::string::npos) {
        body = body.substr(0, body.find('}'));
        auto& list = other_named[current];
        for (std::sregex_iterator it(body.begin(), body.end(), item), end; it != end; ++it)
          list.push_back({std::stol((*it)[2]), (*it)[1]});
        current.clear();
      }
    }
  }

  static bool same(const Range& a, const Range& b) {
    return a.constrained == b.constrained && a.semi == b.semi && a.extensible == b.extensible &&
           (!(a.constrained || a.semi) || a.lb == b.lb) && (!a.constrained || a.ub == b.ub);
  }
  std::string describe_cdd4(Node* p) {
    if (!p->cdd4) return "same";
    return std::string(kind_name(p->cdd4_kind)) + " value" + range_text(p->cdd4_value) + " size" +
           range_text(p->cdd4_size);
  }
  // Pairs a type of this schema with the one at the same place in the other.
  void pair_cdd4(Node* p, const std::string& qn, const std::string& where) {
    auto qi = other.find(qn);
    if (qi == other.end()) die("CDD 4.x digest has no type " + qn + " (at " + where + ")");
    const DigestNode& q = qi->second;
    auto seen = paired.find(p);
    if (seen != paired.end() && seen->second == qn) return;
    std::string before = seen != paired.end() ? describe_cdd4(p) : "";
    std::vector<std::string> names_before;
    for (auto& m : p->members) names_before.push_back(m.cdd4_name);
    for (auto& a : p->alts) names_before.push_back(a.cdd4_name);
    bool first = seen == paired.end();
    paired[p] = qn;
    auto differ = [&](const std::string& what) {
      die(where + ": CDD 4.x changes " + what + ", which the codec cannot express");
    };
    std::string pk = kind_name(p->kind);
    if (pk != q.kind) {
      if (!(p->kind == Kind::Enumerated && q.kind == "Integer")) differ("the kind from " + pk + " to " + q.kind);
      p->cdd4 = true;
      p->cdd4_kind = Kind::Integer;
      p->cdd4_value = q.value;
      p->cdd4_asn_name = q.asn_name;
      p->cdd4_named = other_named[q.asn_name];
    } else {
      switch (p->kind) {
        case Kind::Integer:
          if (!same(p->value, q.value)) {
            p->cdd4 = true;
            p->cdd4_kind = Kind::Integer;
            p->cdd4_value = q.value;
            p->cdd4_named = other_named[q.asn_name];
          }
          break;
        case Kind::Enumerated:
          if (p->root_enum != q.root_enum || p->ext_enum != q.ext_enum || p->extensible != q.extensible)
            differ("the enumerators");
          break;
        case Kind::BitString:
        case Kind::OctetString:
        case Kind::Ia5String:
        case Kind::Utf8String:
        case Kind::NumericString:
          if (!same(p->size, q.size)) differ("the size " + range_text(p->size) + " to " + range_text(q.size));
          break;
        case Kind::SequenceOf:
          if (q.children.size() != 1) differ("the element");
          if (!same(p->size, q.size)) {
            p->cdd4 = true;
            p->cdd4_kind = Kind::SequenceOf;
            p->cdd4_size = q.size;
          }
          pair_cdd4(p->element, q.children[0].type, where + "[]");
          break;
        case Kind::Sequence:
          if (p->members.size() != q.children.size() || p->extensible != q.extensible) differ("the members");
          for (size_t i = 0; i < p->members.size(); ++i) {
            auto& m = p->members[i];
            auto& c = q.children[i];
            std::string pres = m.has_default ? "D" : (m.optional ? "O" : "R");
            if (pres != c.presence || m.extension != c.extension) differ("the presence of " + m.asn_name);
            if (m.asn_name != c.name) m.cdd4_name = c.name;
            pair_cdd4(m.type, c.type, where + "." + m.asn_name);
          }
          break;
        case Kind::Choice:
        case Kind::OpenType:
          if (p->alts.size() != q.children.size() || p->extensible != q.extensible) differ("the alternatives");
          for (size_t i = 0; i < p->alts.size(); ++i) {
            auto& a = p->alts[i];
            auto& c = q.children[i];
            if (a.extension != c.extension) differ("the extension of " + a.asn_name);
            if (a.asn_name != c.name) a.cdd4_name = c.name;
            pair_cdd4(a.type, c.type, where + "." + a.asn_name);
          }
          break;
        default: break;
      }
    }
    if (!first) {
      std::vector<std::string> names_after;
      for (auto& m : p->members) names_after.push_back(m.cdd4_name);
      for (auto& a : p->alts) names_after.push_back(a.cdd4_name);
      if (describe_cdd4(p) != before || names_after != names_before)
        die(where + ": type " + p->schema_name + " is shared in this schema but differs by place in CDD 4.x");
      return;
    }
    if (p->cdd4)
      cdd4_report.push_back(p->schema_name + " (" + p->asn_name +
                            "): " + range_text(p->kind == Kind::SequenceOf ? p->size : p->value) + " -> " +
                            kind_name(p->cdd4_kind) + " " +
                            range_text(p->cdd4_kind == Kind::SequenceOf ? p->cdd4_size : p->cdd4_value));
    for (auto& m : p->members)
      if (!m.cdd4_name.empty()) cdd4_report.push_back(p->schema_name + "." + m.asn_name + ": named " + m.cdd4_name);
    for (auto& a : p->alts)
      if (!a.cdd4_name.empty()) cdd4_report.push_back(p->schema_name + "." + a.asn_name + ": named " + a.cdd4_name);
  }

  bool named_type_exists(const std::string& n) {
    for (auto& [td, name] : named)
      if (name == n) return true;
    return false;
  }
};

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (ch == c) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Generator g;
  std::string ns, model_out, schema_out, model_include, digest_out, cdd4_digest;
  std::vector<std::string> roots, size_files, cdd4_text;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) die("missing value after " + a);
      return argv[++i];
    };
    if (a == "--namespace")
      ns = next();
    else if (a == "--root")
      roots.push_back(next());
    else if (a == "--model")
      model_out = next();
    else if (a == "--model-include")
      model_include = next();
    else if (a == "--schema")
      schema_out = next();
    else if (a == "--check-sizes")
      size_files.push_back(next());
    else if (a == "--interop-size")
      g.interop_size_types.insert(next());
    else if (a == "--digest")
      digest_out = next();
    else if (a == "--cdd4-digest")
      cdd4_digest = next();
    else if (a == "--cdd4-text")
      cdd4_text.push_back(next());
    else if (a == "--open-type") {
      // Parent.member=key:1=TypeA,2=TypeB
      std::string v = next();
      auto eq = v.find('=');
      auto dot = v.find('.');
      auto colon = v.find(':');
      if (eq == std::string::npos || dot == std::string::npos || colon == std::string::npos)
        die("bad --open-type " + v);
      OpenTypeSpec s;
      s.parent = v.substr(0, dot);
      s.member = v.substr(dot + 1, eq - dot - 1);
      s.key = v.substr(eq + 1, colon - eq - 1);
      for (auto& item : split(v.substr(colon + 1), ',')) {
        auto e = item.find('=');
        if (e == std::string::npos) die("bad --open-type item " + item);
        s.alts.push_back({std::stol(item.substr(0, e)), item.substr(e + 1)});
      }
      g.open_types.push_back(s);
    } else
      die("unknown argument " + a);
  }
  if (!size_files.empty() && g.check_sizes(size_files) != 0) return 1;
  g.read_defaults(size_files);
  auto write = [](const std::string& path, const std::string& text) {
    // Leave the file alone when unchanged so that dependents are not rebuilt.
    std::ifstream in(path);
    std::stringstream old;
    old << in.rdbuf();
    if (in && old.str() == text) return;
    std::string tmp = path + ".tmp";
    std::ofstream out(tmp);
    out << text;
    out.close();
    if (!out || std::rename(tmp.c_str(), path.c_str()) != 0) die("cannot write " + path);
  };
  if (!digest_out.empty()) {
    // Only the other dialect's schema, for the main run to compare against.
    if (roots.empty()) die("--digest needs --root");
    for (auto& r : roots) g.node(g.find(r), nullptr, r);
    std::ostringstream d;
    g.write_digest(d);
    write(digest_out, d.str());
    std::cout << "cpm-modelgen: digest of " << g.nodes.size() << " schema types\n";
    return 0;
  }
  if (ns.empty() || roots.empty() || model_out.empty() || schema_out.empty()) {
    if (!size_files.empty()) return 0;
    die("usage: cpm-modelgen --namespace NS --root TYPE... --model FILE --model-include NAME --schema FILE "
        "[--cdd4-digest FILE --cdd4-text MODULE...] | --root TYPE... --digest FILE");
  }
  for (auto& r : roots) g.node(g.find(r), nullptr, r);
  if (!cdd4_digest.empty()) {
    for (auto& f : cdd4_text) g.read_named_numbers(f);
    g.read_digest(cdd4_digest);
    for (auto& r : roots) g.pair_cdd4(g.node(g.find(r), nullptr, r), r, r);
    std::cout << "cpm-modelgen: CDD 4.x differs from this schema in " << g.cdd4_report.size() << " places:\n";
    for (auto& line : g.cdd4_report) std::cout << "  " << line << "\n";
  }
  std::ostringstream m, s;
  g.emit_model(m, ns);
  g.emit_schema(s, ns, model_include, roots);
  write(model_out, m.str());
  write(schema_out, s.str());
  std::cout << "cpm-modelgen: " << ns << ": " << g.nodes.size() << " schema types\n";
  return 0;
}
