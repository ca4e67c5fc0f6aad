// The fuzz targets without libFuzzer: runs LLVMFuzzerTestOneInput on every
// file given (directories: every file inside, sorted), for the regression and
// seed replays in the ordinary build's ctest. Exit 0 when all ran; a finding
// aborts, as under libFuzzer.
//
// --measure: also records, per input, the heap the call needs (peak of live
// bytes above what was live before it, counted in this program's malloc
// family, which operator new and libpcap use too), its largest single
// allocation, its number of allocations and its CPU time, and prints the
// maxima with the inputs that reached them (docs/fuzzing.md, "Bounds"). The
// figures cover the whole target: the decode plus its re-encode checks.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#include <malloc.h>
#define CPM_REPLAY_CAN_MEASURE 1
#else
#define CPM_REPLAY_CAN_MEASURE 0
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

struct HeapCounter {
  bool on = false;
  long long live = 0;       // bytes allocated minus bytes freed since reset()
  long long peak = 0;       // maximum of live
  std::size_t largest = 0;  // largest single request
  std::size_t count = 0;    // allocations
  void reset() { live = peak = 0, largest = count = 0; }
  void add(std::size_t request, std::size_t usable) {
    if (!on) return;
    live += static_cast<long long>(usable);
    peak = std::max(peak, live);
    largest = std::max(largest, request);
    ++count;
  }
  void sub(std::size_t usable) {
    if (on) live -= static_cast<long long>(usable);
  }
};
HeapCounter heap;

}  // namespace

#if CPM_REPLAY_CAN_MEASURE
// glibc's allocator stays the one in use; these wrappers only count.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  void* p = __libc_malloc(n);
  if (p) heap.add(n, malloc_usable_size(p));
  return p;
}
void* calloc(std::size_t n, std::size_t size) {
  void* p = __libc_calloc(n, size);
  if (p) heap.add(n * size, malloc_usable_size(p));
  return p;
}
void* realloc(void* old, std::size_t n) {
  std::size_t before = old ? malloc_usable_size(old) : 0;
  void* p = __libc_realloc(old, n);
  if (p || n == 0) heap.sub(before);
  if (p) heap.add(n, malloc_usable_size(p));
  return p;
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  void* p = __libc_memalign(align, n);
  if (p) heap.add(n, malloc_usable_size(p));
  return p;
}
void* memalign(std::size_t align, std::size_t n) { return aligned_alloc(align, n); }
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  void* p = aligned_alloc(align, n);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) {
  if (!p) return;
  heap.sub(malloc_usable_size(p));
  __libc_free(p);
}
}
#endif

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

template <class T>
struct Max {
  T value{};
  std::string input;
  void see(T v, const std::filesystem::path& p) {
    if (input.empty() || v > value) value = v, input = p.filename().string();
  }
};

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  bool measure = false;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--measure") == 0) {
      measure = true;
      continue;
    }
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("usage: %s [--measure] FILE|DIR...\n", argv[0]);
      return 0;
    }
    fs::path p = argv[i];
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "replay: %s: no such file or directory\n", argv[i]);
      return 2;
    }
  }
  if (measure && !CPM_REPLAY_CAN_MEASURE) {
    std::fprintf(stderr, "replay: --measure needs glibc and a build without AddressSanitizer\n");
    return 2;
  }
  std::sort(files.begin(), files.end());
  Max<std::size_t> size, largest, count;
  Max<long long> peak;
  Max<double> cpu;
  for (auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!measure) {
      LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
      continue;
    }
    heap.reset();
    double t0 = cpu_seconds();
    heap.on = true;
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    heap.on = false;
    double t = cpu_seconds() - t0;
    size.see(bytes.size(), f);
    peak.see(heap.peak, f);
    largest.see(heap.largest, f);
    count.see(heap.count, f);
    cpu.see(t, f);
  }
  std::printf("replay: %zu inputs, no finding\n", files.size());
  if (measure && !files.empty()) {
    std::printf("largest input:            %10zu bytes       (%s)\n", size.value, size.input.c_str());
    std::printf("peak heap of one input:   %10lld bytes       (%s)\n", peak.value, peak.input.c_str());
    std::printf("largest single allocation:%10zu bytes       (%s)\n", largest.value, largest.input.c_str());
    std::printf("allocations of one input: %10zu             (%s)\n", count.value, count.input.c_str());
    std::printf("CPU time of one input:    %10.3f ms         (%s)\n", cpu.value * 1e3, cpu.input.c_str());
  }
  return 0;
}
