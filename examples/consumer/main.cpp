// cpm-consumer FILE: decodes one UPER CPM (either version) with the installed
// cpm::codec and prints what it perceived, one object per line, in SI units.
// Exit 0 decoded, 1 not a valid CPM, 2 usage or I/O error.
#include <cstdio>
#include <fstream>
#include <vector>

#include "cpm/codec.hpp"
#include "cpm/view.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cpm-consumer FILE.uper\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::vector<std::uint8_t> bytes;
  char chunk[4096];
  while (in && (in.read(chunk, sizeof chunk), in.gcount() > 0)) bytes.insert(bytes.end(), chunk, chunk + in.gcount());
  if (!in.eof() || in.bad()) {  // not opened, or a read failed (a directory)
    std::fprintf(stderr, "cpm-consumer: cannot read %s\n", argv[1]);
    return 2;
  }
  cpm::DecodeResult r = cpm::decode(bytes);
  if (!r) {
    std::fprintf(stderr, "cpm-consumer: %s: %s\n", r.error->path.c_str(), r.error->message.c_str());
    return 1;
  }
  cpm::PerceptionView v = cpm::view(*r.message);
  std::printf("CPM v%d from station %u: %zu perceived objects\n", v.version, v.station_id, v.objects.size());
  for (const auto& o : v.objects) {
    std::printf("  object %d", o.id.value_or(-1));
    if (o.x_m && o.y_m) std::printf(" at x %.2f m, y %.2f m", o.x_m->value, o.y_m->value);
    if (!o.classes.empty()) std::printf(", %s", o.classes.front().name.c_str());
    std::printf("\n");
  }
  return 0;
}
