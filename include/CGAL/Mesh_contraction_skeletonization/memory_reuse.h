// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An opt-in, process-wide allocator setting for programs that skeletonize large meshes.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_MEMORY_REUSE_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_MEMORY_REUSE_H

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace CGAL {

/// \ingroup PkgMeshContractionSkeletonizationRef
///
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

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_MEMORY_REUSE_H
