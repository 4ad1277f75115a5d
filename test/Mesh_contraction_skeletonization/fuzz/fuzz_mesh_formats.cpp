// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target for the other input formats: the first byte picks the format ('o' OBJ, 'p' PLY,
// 's' STL; any other byte: the input is skipped), the rest is the file. It is written to a temporary
// file, because read_polygon_soup_for_skeletonization() takes a file name (the format comes from its
// extension, as in the command-line tool), then read, repaired and skeletonized with the invariants
// of fuzz_checks.h. CGAL's OBJ, PLY and STL readers run on these bytes, with only our checks before
// them (the PLY header check, the scan for non-finite coordinates): two crashes of CGAL 5.5's PLY
// reader were found this way. tools/tests/run_fuzz.sh turns a crash input back into a plain file with
// the extension for the regressions folder.

#include "fuzz_checks.h"

#include <cstdint>
#include <cstdio>
#include <fstream>

#include <unistd.h>

namespace {

// One file per process (libFuzzer's -jobs start several), removed at exit.
struct Scratch_files
{
  std::string base;
  Scratch_files()
  {
    const char* dir = std::getenv("TMPDIR");
    base = std::string(dir && *dir ? dir : "/tmp") + "/mcs_fuzz_mesh_formats_" + std::to_string(getpid()) + ".";
  }
  ~Scratch_files()
  {
    for(const char* ext : {"obj", "ply", "stl"})
      std::remove((base + ext).c_str());
  }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1 || size > 4096)
    return 0;
  const char* ext = data[0] == 'o' ? "obj" : data[0] == 'p' ? "ply" : data[0] == 's' ? "stl" : nullptr;
  if(ext == nullptr)
    return 0;
  static const Scratch_files scratch;
  const std::string path = scratch.base + ext;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if(!out)
      return 0;
  }
  std::vector<mcs_fuzz::Point> points;
  mcs_fuzz::Polygons polygons;
  try
  {
    CGAL::read_polygon_soup_for_skeletonization(path, points, polygons);
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error&)
  {
    return 0;
  }
  mcs_fuzz::repair_and_skeletonize(points, polygons, path);
  return 0;
}
