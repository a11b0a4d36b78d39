// The program's global operator new: large blocks (the per-sample arrays, the input text)
// are asked to be backed by transparent huge pages, madvise(MADV_HUGEPAGE), as glibc's
// tunable glibc.malloc.hugetlb=1 does for its mmap'd chunks. A 1 h recording at 1 kHz
// touches about 0.5 GB of fresh memory; with 4 KiB pages that is ~130 000 page faults and
// as many TLB entries, with 2 MiB pages 512 times fewer. The values computed do not change.
// Where the kernel gives no huge pages (THP "never"), madvise fails and nothing changes.
// Memory comes from malloc and goes back with free, as the library's default operators do.
// Not in sanitizer builds: their runtimes replace these operators themselves.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

namespace {

/// Blocks of at least this many bytes are advised (two huge pages: a smaller block rarely
/// holds an aligned 2 MiB range).
constexpr std::size_t kHugePageAdviceBytes = std::size_t{4} << 20;

void advise_huge_pages(void* p, std::size_t n) {
  static const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(p) & ~(page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(p) + n;
  ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice only: a failure changes nothing
}

void* allocate(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  if (n >= kHugePageAdviceBytes) advise_huge_pages(p, n);
  return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#endif
