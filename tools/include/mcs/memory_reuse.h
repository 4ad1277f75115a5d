// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An opt-in, process-wide allocator setting for programs that skeletonize large meshes. Part of the
// command-line tool (the benchmarks and tests use it too), not of the library: it changes the whole
// process, which a library must not do behind its user's back.

#ifndef MCS_TOOLS_MEMORY_REUSE_H
#define MCS_TOOLS_MEMORY_REUSE_H

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__GLIBC__) && defined(__linux__)
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#endif

namespace CGAL {

/// Asks the C library's allocator to keep freed memory for the next allocations instead of handing
/// it back to the system. Call it once, at the start of a program, before other threads run; it
/// changes the allocator for the whole process, which is why the library never calls it itself (the
/// command-line tool does).
///
/// Why: on a mesh of a few hundred thousand vertices every step allocates and frees arrays of tens
/// of megabytes. glibc serves large blocks with `mmap()` and returns freed memory at the top of the
/// heap with `brk()`, so each new array faults in fresh pages, which costs more than the work done
/// in them on some virtual machines. Measured on Loop-subdivided armadillo (416k vertices) on a
/// shared 2-core machine, alternating runs: the input repair took 1.26-1.32 s against 1.42-1.51 s;
/// over the whole pipeline, 23% fewer page faults and 1.25-1.33 s of system time against 1.40-1.84
/// s, the same peak memory, and a wall time within that machine's noise
/// (benchmark/Mesh_contraction_skeletonization/RESULTS.md).
///
/// What it sets (glibc only): the `mmap()` threshold to 32 MiB, the largest glibc accepts on 64-bit
/// systems (larger blocks still come from `mmap()` and go back to the system when freed), and the
/// trim threshold to its maximum, so that freed memory stays in the heap. Setting either also stops
/// glibc's own adjustment of the thresholds.
/// \returns `true` if the settings were applied; `false` with another C library or where malloc is
/// replaced (e.g. under AddressSanitizer, whose `mallopt()` accepts nothing); nothing changes then.
inline bool keep_freed_memory_for_reuse()
{
#if defined(__GLIBC__)
  const bool threshold = ::mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim = ::mallopt(M_TRIM_THRESHOLD, 0x7fffffff) == 1;
  return threshold && trim;
#else
  return false;
#endif
}

/// Runs the program again, from its start, with glibc's allocator asking the kernel for transparent
/// huge pages (the tunable `glibc.malloc.hugetlb=1`, glibc 2.35 and later) when the system gives
/// them only to programs that ask (`/sys/kernel/mm/transparent_hugepage/enabled` reads
/// `[madvise]`, Debian's default). Call it first thing in `main()`, with `main()`'s `argv`; it
/// returns (with `false`) when it does not apply: another C library or system, huge pages `always`
/// or `never`, the tunable already set, the program already re-run, or `execv()` failing. Like
/// `keep_freed_memory_for_reuse()`, the library never calls it itself (the command-line tool does).
///
/// Why: glibc's tunables are read when a program starts, so a running program cannot switch them on
/// for itself; re-running it with the variable set is the only way. With 2 MiB pages, the arrays of
/// a large mesh fault in 512 times fewer pages. Measured with the command-line tool on
/// Loop-subdivided armadillo (416k vertices), alternating runs on a shared 2-core machine: 4.62-4.82
/// s against 5.18-5.44 s of wall time, the same peak memory (480-494 MiB) and the same skeleton.
/// A library user gets the same by starting the program with
/// `GLIBC_TUNABLES=glibc.malloc.hugetlb=1` in its environment.
inline bool rerun_with_transparent_huge_pages(char** argv)
{
#if defined(__GLIBC__) && defined(__linux__)
  const char* const marker = "CGAL_MCS_RERUN_WITH_HUGE_PAGES";
  if(argv == nullptr || argv[0] == nullptr || std::getenv(marker) != nullptr)
    return false;
  std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
  const std::string mode((std::istreambuf_iterator<char>(setting)), std::istreambuf_iterator<char>());
  if(mode.find("[madvise]") == std::string::npos)
    return false;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const bool had_tunables = tunables != nullptr;
  const std::string original = had_tunables ? tunables : ""; // a copy: setenv() replaces the string
  if(original.find("glibc.malloc.hugetlb") != std::string::npos)
    return false;
  const std::string value = original + (original.empty() ? "" : ":") + "glibc.malloc.hugetlb=1";
  if(::setenv(marker, "1", 1) != 0 || ::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
    return false;
  ::execv("/proc/self/exe", argv);
  // still here: the program was not replaced; it goes on with the settings it started with (the
  // marker stays, so that it is not tried again)
  if(had_tunables)
    ::setenv("GLIBC_TUNABLES", original.c_str(), 1);
  else
    ::unsetenv("GLIBC_TUNABLES");
  return false;
#else
  (void)argv;
  return false;
#endif
}

} // namespace CGAL

#endif // MCS_TOOLS_MEMORY_REUSE_H
