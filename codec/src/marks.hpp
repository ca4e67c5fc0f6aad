// What the writers (JER, text) show of a lenient reading (decode_lenient):
// where reading stopped, and which members break a constraint. A writer given
// Marks keeps the path of the member it prints, spelt as the decoder spells it,
// to match the diagnostics' paths.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "cpm/codec.hpp"
#include "uper.hpp"

namespace cpm::detail {

class Marks {
 public:
  Marks(const LenientResult& r, bool cdd4) : result_(r) {
    path.cdd4 = cdd4;
    for (auto& v : r.violations) by_path_[v.path].push_back(&v);
    if (r.stopped) stop_ = r.stopped->path;
  }

  uper::Path path;  // of the member being printed

  enum class At {
    Print,  // read: print it (and what it holds)
    Stop,   // reading stopped in it: show where, and nothing of it
    Skip,   // after the stop: not read
  };
  // On entering the member at `path`. Members come in the order they were read.
  At enter() {
    if (!stop_ || passed_) return stop_ ? At::Skip : At::Print;
    if (path.spells(*stop_)) {
      passed_ = true;
      return At::Stop;
    }
    return At::Print;  // before the stop, or on the way to it
  }
  // Reading stopped at the message itself (its first bits): nothing to print.
  bool stopped_at_root() const { return stop_ && stop_->empty(); }

  // The violations of the member at `path`; each is returned once.
  std::vector<const Diagnostic*> take_here() {
    if (by_path_.empty()) return {};  // (no path to make)
    auto it = by_path_.find(path.str());
    if (it == by_path_.end()) return {};
    auto v = std::move(it->second);
    by_path_.erase(it);
    return v;
  }
  // The violations no printed member took (e.g. at the message itself).
  std::vector<const Diagnostic*> untaken() const {
    std::vector<const Diagnostic*> out;
    for (auto& [p, v] : by_path_) out.insert(out.end(), v.begin(), v.end());
    return out;
  }
  const LenientResult& result() const { return result_; }

 private:
  const LenientResult& result_;
  std::optional<std::string> stop_;
  bool passed_ = false;
  std::map<std::string, std::vector<const Diagnostic*>> by_path_;
};

// "(1..101), bit 345" for a violation, as the writers show it.
inline std::string rule_and_bit(const Diagnostic& d) {
  std::string s = d.rule.empty() ? cpm::to_string(d.code) : d.rule;
  if (d.bit_offset != Diagnostic::npos) s += ", bit " + std::to_string(d.bit_offset);
  return s;
}

}  // namespace cpm::detail
